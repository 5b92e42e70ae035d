within Modelica.Mechanics.Rotational.Sensors;
model RelSpeedSensor "Relative angular velocity of two flanges as output signal"
  extends Modelica.Mechanics.Rotational.Interfaces.PartialRelativeSensor;
  SI.Angle phi_rel(start=0) "Angle flange_b.phi - flange_a.phi";
  Modelica.Blocks.Interfaces.RealOutput w_rel(unit="rad/s") "Relative angular velocity der(phi_rel)";
equation
  phi_rel = flange_b.phi - flange_a.phi;
  w_rel = der(phi_rel);
  0 = flange_a.tau;
end RelSpeedSensor;
