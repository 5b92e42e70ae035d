within Modelica.Thermal.HeatTransfer;
package Celsius "Sources and sensors with temperatures in degree Celsius"
  extends Modelica.Icons.Package;
end Celsius;
