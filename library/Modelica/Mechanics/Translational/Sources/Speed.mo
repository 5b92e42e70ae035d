within Modelica.Mechanics.Translational.Sources;
model Speed "Flange moved at the velocity of an input signal (exactly, or through a first-order filter)"
  extends Modelica.Mechanics.Translational.Interfaces.PartialElementaryOneFlangeAndSupport2(
    s(start=0, fixed=true, stateSelect=StateSelect.prefer));
  parameter Boolean exact = false "If true, the flange follows v_ref exactly; else through a first-order filter"
    annotation(Evaluate=true);
  parameter SI.Frequency f_crit = 50 "Critical frequency of the filter (exact = false)";
  SI.Velocity v(stateSelect=if exact then StateSelect.default else StateSelect.prefer)
    "Velocity of the flange relative to the support";
  SI.Acceleration a "Acceleration relative to the support (exact = true: not computed, 0)";
  Modelica.Blocks.Interfaces.RealInput v_ref(unit="m/s") "Demanded velocity relative to the support";
protected
  parameter SI.AngularFrequency w_crit = 2*Modelica.Constants.pi*f_crit "Critical angular frequency of the filter";
initial equation
  // the filter starts settled on the demanded velocity
  if not exact then
    v = v_ref;
  end if;
equation
  v = der(s);
  if exact then
    v = v_ref;
    a = 0;
  else
    // first-order lag v = v_ref/(1 + s/w_crit)
    a = der(v);
    a = (v_ref - v)*w_crit;
  end if;
end Speed;
