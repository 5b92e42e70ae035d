within Modelica.Thermal.HeatTransfer;
package Components "Lumped thermal elements"
  extends Modelica.Icons.Package;
end Components;
