within Modelica.Mechanics.Rotational.Sensors;
model RelAngleSensor "Relative angle of two flanges as output signal"
  extends Modelica.Mechanics.Rotational.Interfaces.PartialRelativeSensor;
  Modelica.Blocks.Interfaces.RealOutput phi_rel(unit="rad", displayUnit="deg") "Angle flange_b.phi - flange_a.phi";
equation
  phi_rel = flange_b.phi - flange_a.phi;
  0 = flange_a.tau;
end RelAngleSensor;
