within Modelica.Mechanics.Rotational.Interfaces;
partial model PartialTwoFlangesAndSupport
  "Component with two flanges and an optional support (support made available through InternalSupport)"
  parameter Boolean useSupport = false "If true, the support flange exists; else the component is fixed to ground"
    annotation(Evaluate=true);
  Flange_a flange_a "Driving flange";
  Flange_b flange_b "Driven flange";
  Support support if useSupport "Optional support or housing";
protected
  InternalSupport internalSupport(tau=-flange_a.tau - flange_b.tau) "Support as seen by the equations of the component";
  Modelica.Mechanics.Rotational.Components.Fixed fixed if not useSupport "Ground used when there is no support";
equation
  connect(internalSupport.flange, support);
  connect(internalSupport.flange, fixed.flange);
end PartialTwoFlangesAndSupport;
