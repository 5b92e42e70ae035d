within Modelica.Thermal.HeatTransfer;
package Examples "Demonstration models of heat transfer"
  extends Modelica.Icons.ExamplesPackage;
end Examples;
