within Modelica.Mechanics.Rotational;
package Sensors "Sensors of rotational quantities"
  extends Modelica.Icons.SensorsPackage;
end Sensors;
