within NavalArchitecture.Subsystems;
model ElectricalToThrustPropeller "700-size motor, 2.35 planetary gearbox, B3-50 propeller"
  extends ElectricalToThrust(redeclare Components.Motors.Speed700Motor motor,
    redeclare Components.Gearboxes.Planetary235Gearbox gearbox,
    redeclare Components.Propellers.B3_50_PD080_D65Propeller propeller);
end ElectricalToThrustPropeller;
