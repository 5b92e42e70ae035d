within Modelica.Mechanics.Translational.Sources;
model Position "Flange moved to the position of an input signal (exactly, or through a second-order filter)"
  extends Modelica.Mechanics.Translational.Interfaces.PartialElementaryOneFlangeAndSupport2(
    s(stateSelect=if exact then StateSelect.default else StateSelect.prefer));
  parameter Boolean exact = false "If true, the flange follows s_ref exactly; else through a second-order filter"
    annotation(Evaluate=true);
  parameter SI.Frequency f_crit = 50 "Critical frequency of the filter (exact = false)";
  SI.Velocity v(start=0, stateSelect=if exact then StateSelect.default else StateSelect.prefer)
    "Velocity relative to the support (exact = true: not computed, 0)";
  SI.Acceleration a(start=0) "Acceleration relative to the support (exact = true: not computed, 0)";
  Modelica.Blocks.Interfaces.RealInput s_ref(unit="m") "Demanded position relative to the support";
protected
  parameter SI.AngularFrequency w_crit = 2*Modelica.Constants.pi*f_crit "Critical angular frequency of the filter";
  constant Real af = 1.3617 "Coefficient of s of the critically damped Bessel filter";
  constant Real bf = 0.6180 "Coefficient of s^2 of the critically damped Bessel filter";
initial equation
  // the filter starts on the demanded position (v and a from their start values)
  if not exact then
    s = s_ref;
  end if;
equation
  if exact then
    s = s_ref;
    v = 0;
    a = 0;
  else
    // second-order Bessel filter s = s_ref/(1 + af/w_crit*p + bf/w_crit^2*p^2)
    v = der(s);
    a = der(v);
    a = ((s_ref - s)*w_crit - af*v)*(w_crit/bf);
  end if;
end Position;
