within Modelica.Thermal.HeatTransfer;
package Sensors "Thermal sensors"
  extends Modelica.Icons.SensorsPackage;
end Sensors;
