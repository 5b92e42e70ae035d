within NavalArchitecture.Subsystems;
model WindToElectrical "A wind turbine with its generator wired to the pins"
  extends Interfaces.PartialEnergySource;
  replaceable Components.Windmills.Rotor80cmWindmill windmill constrainedby Components.Windmills.PartialWindmill "The turbine";
equation
  connect(windmill.frame_a, frame_a);
  connect(windmill.p, p);
  connect(windmill.n, n);
  P_source = windmill.P_wind;
end WindToElectrical;
