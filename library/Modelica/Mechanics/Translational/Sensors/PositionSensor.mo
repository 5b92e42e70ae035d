within Modelica.Mechanics.Translational.Sensors;
model PositionSensor "Absolute position of a flange as output signal"
  extends Modelica.Mechanics.Translational.Interfaces.PartialAbsoluteSensor;
  Modelica.Blocks.Interfaces.RealOutput s(unit="m") "Absolute position of the flange";
equation
  s = flange.s;
end PositionSensor;
