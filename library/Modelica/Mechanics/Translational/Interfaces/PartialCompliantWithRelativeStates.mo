within Modelica.Mechanics.Translational.Interfaces;
partial model PartialCompliantWithRelativeStates
  "Massless element transmitting a force f between two flanges, with relative position and velocity as preferred states"
  extends PartialTwoFlanges;
  parameter StateSelect stateSelect = StateSelect.prefer "Priority to use s_rel and v_rel as states"
    annotation(HideResult=true);
  parameter SI.Distance s_nominal = 1e-4 "Nominal value of s_rel (for scaling)";
  SI.Position s_rel(start=0, stateSelect=stateSelect, nominal=s_nominal) "Elongation (= flange_b.s - flange_a.s)";
  SI.Velocity v_rel(start=0, stateSelect=stateSelect) "Relative velocity (= der(s_rel))";
  SI.Force f "Force through the element, positive when it pushes the flanges apart";
equation
  s_rel = flange_b.s - flange_a.s;
  v_rel = der(s_rel);
  flange_b.f = f;
  flange_a.f = -f;
end PartialCompliantWithRelativeStates;
