within NavalArchitecture.Subsystems;
model ElectricalToThrustPropeller "700-size motor, 2.35 planetary gearbox, B3-50 propeller"
  extends ElectricalToThrust(redeclare replaceable Components.Motors.Speed700Motor motor,
    redeclare replaceable Components.Gearboxes.Planetary235Gearbox gearbox,
    redeclare replaceable Components.Propellers.B3_50_PD080_D65Propeller propeller);
end ElectricalToThrustPropeller;
