within Modelica.Mechanics.Translational.Interfaces;
partial model PartialElementaryOneFlangeAndSupport2
  "Component with one flange and an optional support, written with equations (no internal components)"
  parameter Boolean useSupport = false "If true, the support flange exists; else the support is at position 0"
    annotation(Evaluate=true, HideResult=true);
  SI.Length s = flange.s - s_support "Position of the flange relative to the support";
  Flange_b flange "Driven flange";
  Support support(s=s_support, f=-flange.f) if useSupport "Optional support or housing";
protected
  SI.Length s_support "Position of the support (0 when there is no support flange)";
equation
  if not useSupport then
    s_support = 0;
  end if;
end PartialElementaryOneFlangeAndSupport2;
