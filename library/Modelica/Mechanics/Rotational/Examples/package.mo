within Modelica.Mechanics.Rotational;
package Examples "Demonstration models of the rotational library"
  extends Modelica.Icons.ExamplesPackage;
end Examples;
