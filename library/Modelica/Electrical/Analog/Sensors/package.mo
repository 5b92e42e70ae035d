within Modelica.Electrical.Analog;
package Sensors "Ideal sensors of potential, voltage, current and power"
  extends Modelica.Icons.SensorsPackage;
end Sensors;
