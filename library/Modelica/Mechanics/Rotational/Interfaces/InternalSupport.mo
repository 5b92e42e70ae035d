within Modelica.Mechanics.Rotational.Interfaces;
model InternalSupport "Adapter between the equations of a component and its optional support flange"
  input SI.Torque tau "Reaction torque on the support, from the component's torque balance";
  SI.Angle phi "Angle of the support";
  Flange_a flange "Connected to the support connector if it is used, else to an internal fixed point";
equation
  flange.tau = -tau;
  flange.phi = phi;
end InternalSupport;
