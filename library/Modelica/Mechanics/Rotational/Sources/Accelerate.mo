within Modelica.Mechanics.Rotational.Sources;
model Accelerate "Flange rotated with the angular acceleration given by an input signal"
  extends Modelica.Mechanics.Rotational.Interfaces.PartialElementaryOneFlangeAndSupport2;
  SI.Angle phi(start=0, fixed=true, stateSelect=StateSelect.prefer) "Angle of the flange relative to the support";
  SI.AngularVelocity w(start=0, fixed=true, stateSelect=StateSelect.prefer) "Angular velocity relative to the support";
  SI.AngularAcceleration a "Angular acceleration relative to the support";
  Modelica.Blocks.Interfaces.RealInput a_ref(unit="rad/s2") "Demanded angular acceleration";
equation
  phi = flange.phi - phi_support;
  w = der(phi);
  a = der(w);
  a = a_ref;
end Accelerate;
