within Modelica.Mechanics.Translational.Sensors;
model RelAccSensor "Relative acceleration of two flanges as output signal"
  extends Modelica.Mechanics.Translational.Interfaces.PartialRelativeSensor;
  SI.Position s_rel "Distance flange_b.s - flange_a.s";
  SI.Velocity v_rel "Relative velocity der(s_rel)";
  Modelica.Blocks.Interfaces.RealOutput a_rel(unit="m/s2") "Relative acceleration der(v_rel)";
equation
  s_rel = flange_b.s - flange_a.s;
  v_rel = der(s_rel);
  a_rel = der(v_rel);
  // an ideal sensor transmits no force
  0 = flange_a.f;
end RelAccSensor;
