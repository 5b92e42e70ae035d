within Modelica.Mechanics.Translational.Sensors;
model RelSpeedSensor "Relative velocity of two flanges as output signal"
  extends Modelica.Mechanics.Translational.Interfaces.PartialRelativeSensor;
  SI.Position s_rel "Distance flange_b.s - flange_a.s";
  Modelica.Blocks.Interfaces.RealOutput v_rel(unit="m/s") "Relative velocity der(s_rel)";
equation
  s_rel = flange_b.s - flange_a.s;
  v_rel = der(s_rel);
  0 = flange_a.f;
end RelSpeedSensor;
