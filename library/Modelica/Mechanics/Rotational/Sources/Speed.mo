within Modelica.Mechanics.Rotational.Sources;
model Speed "Flange turned at the angular velocity of an input signal (exactly, or through a first-order filter)"
  extends Modelica.Mechanics.Rotational.Interfaces.PartialElementaryOneFlangeAndSupport2;
  parameter Boolean exact = false "If true, the flange follows w_ref exactly; else through a first-order filter"
    annotation(Evaluate=true);
  parameter SI.Frequency f_crit = 50 "Critical frequency of the filter (exact = false)";
  SI.Angle phi(start=0, fixed=true, stateSelect=StateSelect.prefer) "Angle of the flange relative to the support";
  SI.AngularVelocity w(stateSelect=if exact then StateSelect.default else StateSelect.prefer)
    "Angular velocity of the flange relative to the support";
  SI.AngularAcceleration a "Angular acceleration relative to the support (exact = true: not computed, 0)";
  Modelica.Blocks.Interfaces.RealInput w_ref(unit="rad/s") "Demanded angular velocity relative to the support";
protected
  parameter SI.AngularFrequency w_crit = 2*Modelica.Constants.pi*f_crit "Critical angular frequency of the filter";
initial equation
  // the filter starts settled on the demanded speed
  if not exact then
    w = w_ref;
  end if;
equation
  phi = flange.phi - phi_support;
  w = der(phi);
  if exact then
    // the input is imposed as it is (it is differentiated if the drive train needs its rate)
    w = w_ref;
    a = 0;
  else
    // first-order lag w = w_ref/(1 + s/w_crit)
    a = der(w);
    a = (w_ref - w)*w_crit;
  end if;
end Speed;
