within Modelica.Mechanics.Rotational.Sources;
model Position "Flange turned to the angle of an input signal (exactly, or through a second-order filter)"
  extends Modelica.Mechanics.Rotational.Interfaces.PartialElementaryOneFlangeAndSupport2;
  parameter Boolean exact = false "If true, the flange follows phi_ref exactly; else through a second-order filter"
    annotation(Evaluate=true);
  parameter SI.Frequency f_crit = 50 "Critical frequency of the filter (exact = false)";
  SI.Angle phi(stateSelect=if exact then StateSelect.default else StateSelect.prefer)
    "Angle of the flange relative to the support";
  SI.AngularVelocity w(start=0, stateSelect=if exact then StateSelect.default else StateSelect.prefer)
    "Angular velocity relative to the support (exact = true: not computed, 0)";
  SI.AngularAcceleration a(start=0) "Angular acceleration relative to the support (exact = true: not computed, 0)";
  Modelica.Blocks.Interfaces.RealInput phi_ref(final quantity="Angle", final unit="rad", displayUnit="deg")
    "Demanded angle relative to the support";
protected
  parameter SI.AngularFrequency w_crit = 2*Modelica.Constants.pi*f_crit "Critical angular frequency of the filter";
  constant Real af = 1.3617 "Coefficient of s of the critically damped Bessel filter";
  constant Real bf = 0.6180 "Coefficient of s^2 of the critically damped Bessel filter";
initial equation
  // the filter starts on the demanded angle (w and a from their start values)
  if not exact then
    phi = phi_ref;
  end if;
equation
  phi = flange.phi - phi_support;
  if exact then
    phi = phi_ref;
    w = 0;
    a = 0;
  else
    // second-order Bessel filter phi = phi_ref/(1 + af/w_crit*s + bf/w_crit^2*s^2)
    w = der(phi);
    a = der(w);
    a = ((phi_ref - phi)*w_crit - af*w)*(w_crit/bf);
  end if;
end Position;
