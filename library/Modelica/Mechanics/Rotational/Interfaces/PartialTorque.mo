within Modelica.Mechanics.Rotational.Interfaces;
partial model PartialTorque "Torque acting between the flange and the (optional) support"
  extends PartialElementaryOneFlangeAndSupport2;
  SI.Angle phi "Angle of the flange relative to the support (= flange.phi - phi_support)";
equation
  phi = flange.phi - phi_support;
end PartialTorque;
