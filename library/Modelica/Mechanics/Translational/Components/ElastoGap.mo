within Modelica.Mechanics.Translational.Components;
model ElastoGap "Spring and damper in parallel that act only in contact (compression below s_rel0)"
  extends Modelica.Mechanics.Translational.Interfaces.PartialCompliantWithRelativeStates;
  parameter SI.TranslationalSpringConstant c(final min=0, start=1) "Spring constant";
  parameter SI.TranslationalDampingConstant d(final min=0, start=1) "Damping constant";
  parameter SI.Position s_rel0 = 0 "Unstretched spring length (the gap closes below it)";
  parameter SI.Force f_ref(min=0) = c*s_ref "Spring force at the compression s_ref"
    annotation(Dialog(tab="Advanced"));
  parameter SI.Length s_ref(min=Modelica.Constants.eps) = 1
    "Compression at which the spring force equals f_ref"
    annotation(Dialog(tab="Advanced"));
  parameter Real n(final min=1) = 1 "Exponent of the spring law f_c = -f_ref*|(s_rel - s_rel0)/s_ref|^n";
  extends Modelica.Thermal.HeatTransfer.Interfaces.PartialElementaryConditionalHeatPortWithoutT;
  Boolean contact "True while the flanges are in contact (s_rel < s_rel0)";
protected
  Real ratio "Compression relative to s_ref (negative in contact)";
  SI.Force f_c "Spring force (<= 0: it only pushes the flanges apart)";
  SI.Force f_d2 "Linear damping force in contact";
  SI.Force f_d "Damping force, limited to |f_d| <= |f_c| so that the contact never pulls";
equation
  contact = s_rel < s_rel0;
  ratio = (s_rel - s_rel0)/s_ref;
  // Hertz-like spring law, zero without contact; continuous with its first derivative
  // at the contact point for n > 1, so no event is needed for it.
  f_c = smooth(1, noEvent(if contact then -f_ref*abs(ratio)^n else 0));
  f_d2 = if contact then d*v_rel else 0;
  // The damper cannot make the total force f_c + f_d pull the flanges together (f > 0)
  // nor push harder than twice the spring: f_d is clipped to [f_c, -f_c].
  f_d = smooth(0, noEvent(if contact then min(max(f_d2, f_c), -f_c) else 0));
  f = f_c + f_d;
  lossPower = f_d*v_rel;
end ElastoGap;
