within Modelica.Mechanics.Rotational.Sensors;
model RelAccSensor "Relative angular acceleration of two flanges as output signal"
  extends Modelica.Mechanics.Rotational.Interfaces.PartialRelativeSensor;
  SI.Angle phi_rel(start=0) "Angle flange_b.phi - flange_a.phi";
  SI.AngularVelocity w_rel(start=0) "Relative angular velocity der(phi_rel)";
  Modelica.Blocks.Interfaces.RealOutput a_rel(unit="rad/s2") "Relative angular acceleration der(w_rel)";
equation
  phi_rel = flange_b.phi - flange_a.phi;
  w_rel = der(phi_rel);
  a_rel = der(w_rel);
  // an ideal sensor transmits no torque
  0 = flange_a.tau;
end RelAccSensor;
