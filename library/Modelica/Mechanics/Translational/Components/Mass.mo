within Modelica.Mechanics.Translational.Components;
model Mass "Rigid sliding mass (Newton's second law along the axis)"
  parameter SI.Mass m(min=0, start=1) "Mass";
  parameter StateSelect stateSelect = StateSelect.default "Priority to use s and v as states"
    annotation(HideResult=true);
  extends Modelica.Mechanics.Translational.Interfaces.PartialRigid(L=0, s(start=0, stateSelect=stateSelect));
  SI.Velocity v(start=0, stateSelect=stateSelect) "Absolute velocity (= der(s))";
  SI.Acceleration a(start=0) "Absolute acceleration (= der(v))";
equation
  v = der(s);
  a = der(v);
  // the two cut forces are the only forces on the body
  m*a = flange_a.f + flange_b.f;
end Mass;
