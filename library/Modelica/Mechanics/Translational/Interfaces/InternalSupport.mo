within Modelica.Mechanics.Translational.Interfaces;
model InternalSupport "Adapter between the equations of a component and its optional support flange"
  input SI.Force f "Reaction force on the support, from the component's force balance";
  SI.Position s "Position of the support";
  Flange_a flange "Connected to the support connector if it is used, else to an internal fixed point";
equation
  flange.f = -f;
  flange.s = s;
end InternalSupport;
