within Modelica.Electrical.Analog;
package Examples "Circuits that can be simulated, with MSL reference results"
  extends Modelica.Icons.ExamplesPackage;
end Examples;
