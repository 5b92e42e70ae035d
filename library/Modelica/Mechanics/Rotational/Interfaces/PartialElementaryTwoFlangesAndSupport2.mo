within Modelica.Mechanics.Rotational.Interfaces;
partial model PartialElementaryTwoFlangesAndSupport2
  "Component with two flanges and an optional support, written with equations (no internal components)"
  parameter Boolean useSupport = false "If true, the support flange exists; else the support angle is 0"
    annotation(Evaluate=true, HideResult=true);
  Flange_a flange_a "Driving flange";
  Flange_b flange_b "Driven flange";
  Support support(phi=phi_support, tau=-flange_a.tau - flange_b.tau) if useSupport "Optional support or housing";
protected
  SI.Angle phi_support "Angle of the support (0 when there is no support flange)";
equation
  if not useSupport then
    phi_support = 0;
  end if;
end PartialElementaryTwoFlangesAndSupport2;
