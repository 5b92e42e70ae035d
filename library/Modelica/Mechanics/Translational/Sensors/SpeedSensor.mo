within Modelica.Mechanics.Translational.Sensors;
model SpeedSensor "Absolute velocity of a flange as output signal"
  extends Modelica.Mechanics.Translational.Interfaces.PartialAbsoluteSensor;
  Modelica.Blocks.Interfaces.RealOutput v(unit="m/s") "Absolute velocity of the flange";
equation
  v = der(flange.s);
end SpeedSensor;
