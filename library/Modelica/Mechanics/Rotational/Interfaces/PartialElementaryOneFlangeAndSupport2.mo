within Modelica.Mechanics.Rotational.Interfaces;
partial model PartialElementaryOneFlangeAndSupport2
  "Component with one flange and an optional support, written with equations (no internal components)"
  parameter Boolean useSupport = false "If true, the support flange exists; else the support angle is 0"
    annotation(Evaluate=true, HideResult=true);
  Flange_b flange "Driven flange";
  Support support(phi=phi_support, tau=-flange.tau) if useSupport "Optional support or housing";
protected
  SI.Angle phi_support "Angle of the support (0 when there is no support flange)";
equation
  if not useSupport then
    phi_support = 0;
  end if;
end PartialElementaryOneFlangeAndSupport2;
