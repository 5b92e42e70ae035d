within Modelica.Electrical.Analog.Examples;
package OpAmps "Circuits with operational amplifiers"
  extends Modelica.Icons.ExamplesPackage;
end OpAmps;
