within NavalArchitecture.Subsystems;
partial model ElectricalToThrust "Motor, gearbox and propeller on one shaft line (the paper's subsystem)"
  extends Interfaces.PartialPropulsion;
  replaceable Components.Motors.PartialMotor motor constrainedby Components.Motors.PartialMotor(r = {-0.7, 0.15}) "Motor";
  replaceable Components.Gearboxes.PartialGearbox gearbox constrainedby Components.Gearboxes.PartialGearbox(r = {-0.8, 0.1}) "Gearbox";
  replaceable Components.Propellers.PartialPropeller propeller constrainedby Components.Propellers.PartialPropeller(r = {-1.05, 0.05}) "Propeller";
equation
  connect(p, motor.p);
  connect(motor.n, n);
  connect(motor.flange, gearbox.flange_a);
  connect(gearbox.flange_b, propeller.flange);
  connect(motor.frame_a, frame_a);
  connect(gearbox.frame_a, frame_a);
  connect(propeller.frame_a, frame_a);
  motor_speed_rpm = motor.speed_rpm;
  thrust = propeller.T;
  P_shaft = propeller.P_shaft;
  P_thrust = propeller.P_thrust;
end ElectricalToThrust;
