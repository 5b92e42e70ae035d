within Modelica.Mechanics.Translational.Sensors;
model AccSensor "Absolute acceleration of a flange as output signal"
  extends Modelica.Mechanics.Translational.Interfaces.PartialAbsoluteSensor;
  SI.Velocity v "Absolute velocity of the flange";
  Modelica.Blocks.Interfaces.RealOutput a(unit="m/s2") "Absolute acceleration of the flange";
equation
  v = der(flange.s);
  a = der(v);
end AccSensor;
