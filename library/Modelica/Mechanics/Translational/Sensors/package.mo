within Modelica.Mechanics.Translational;
package Sensors "Sensors of translational quantities"
  extends Modelica.Icons.SensorsPackage;
end Sensors;
