within Modelica.Mechanics.Rotational.Sensors;
model SpeedSensor "Absolute angular velocity of a flange as output signal"
  extends Modelica.Mechanics.Rotational.Interfaces.PartialAbsoluteSensor;
  Modelica.Blocks.Interfaces.RealOutput w(unit="rad/s") "Absolute angular velocity of the flange";
equation
  w = der(flange.phi);
end SpeedSensor;
