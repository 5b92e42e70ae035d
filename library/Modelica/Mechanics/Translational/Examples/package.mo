within Modelica.Mechanics.Translational;
package Examples "Demonstration models of the translational library"
  extends Modelica.Icons.ExamplesPackage;
end Examples;
