within NavalArchitecture.Subsystems;
model ElectricalToThrustJet "700-size motor driving a 37 mm water jet directly (the paper's jet alternative)"
  extends Interfaces.PartialPropulsion;
  replaceable Components.Motors.Speed700Motor motor constrainedby Components.Motors.PartialMotor(r = {-0.7, 0.15}) "Motor";
  replaceable Components.Gearboxes.DirectDrive gearbox constrainedby Components.Gearboxes.PartialGearbox(r = {-0.8, 0.1}) "Coupling";
  replaceable Components.Jets.Jet37WaterJet jet constrainedby Components.Jets.PartialJet(r = {-0.95, 0.05}) "Water jet";
equation
  connect(p, motor.p);
  connect(motor.n, n);
  connect(motor.flange, gearbox.flange_a);
  connect(gearbox.flange_b, jet.flange);
  connect(motor.frame_a, frame_a);
  connect(gearbox.frame_a, frame_a);
  connect(jet.frame_a, frame_a);
  motor_speed_rpm = motor.speed_rpm;
  thrust = jet.T;
  P_shaft = jet.P_shaft;
  P_thrust = jet.P_thrust;
end ElectricalToThrustJet;
