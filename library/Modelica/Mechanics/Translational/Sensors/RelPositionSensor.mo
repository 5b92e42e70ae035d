within Modelica.Mechanics.Translational.Sensors;
model RelPositionSensor "Distance between two flanges as output signal"
  extends Modelica.Mechanics.Translational.Interfaces.PartialRelativeSensor;
  Modelica.Blocks.Interfaces.RealOutput s_rel(unit="m") "Distance flange_b.s - flange_a.s";
equation
  s_rel = flange_b.s - flange_a.s;
  0 = flange_a.f;
end RelPositionSensor;
