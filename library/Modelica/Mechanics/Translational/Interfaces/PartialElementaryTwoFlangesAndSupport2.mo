within Modelica.Mechanics.Translational.Interfaces;
partial model PartialElementaryTwoFlangesAndSupport2
  "Component with two flanges and an optional support, written with equations (no internal components)"
  parameter Boolean useSupport = false "If true, the support flange exists; else the support is at position 0"
    annotation(Evaluate=true, HideResult=true);
  Flange_a flange_a "Left flange";
  Flange_b flange_b "Right flange";
  Support support(s=s_support, f=-flange_a.f - flange_b.f) if useSupport "Optional support or housing";
protected
  SI.Length s_support "Position of the support (0 when there is no support flange)";
equation
  if not useSupport then
    s_support = 0;
  end if;
end PartialElementaryTwoFlangesAndSupport2;
