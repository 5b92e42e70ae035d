within PlanarMechanics;
package Sensors "Absolute and relative kinematic sensors with signal outputs"
  extends Modelica.Icons.SensorsPackage;
end Sensors;
