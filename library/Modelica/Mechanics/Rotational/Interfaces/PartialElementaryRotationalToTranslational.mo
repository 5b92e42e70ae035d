within Modelica.Mechanics.Rotational.Interfaces;
partial model PartialElementaryRotationalToTranslational
  "Converter of rotational into translational motion, with optional rotational and translational supports"
  parameter Boolean useSupportR = false
    "If true, the rotational support flange exists; else its angle is 0"
    annotation(Evaluate=true, HideResult=true);
  parameter Boolean useSupportT = false
    "If true, the translational support flange exists; else its position is 0"
    annotation(Evaluate=true, HideResult=true);
  Flange_a flangeR "Flange of the rotational shaft";
  Modelica.Mechanics.Translational.Interfaces.Flange_b flangeT "Flange of the translational rod";
  Support supportR(phi=phi_supportR, tau=-flangeR.tau) if useSupportR
    "Optional rotational support or housing";
  Modelica.Mechanics.Translational.Interfaces.Support supportT(s=s_supportT, f=-flangeT.f)
    if useSupportT "Optional translational support or housing";
protected
  SI.Angle phi_supportR "Angle of the rotational support (0 without the support flange)";
  SI.Position s_supportT "Position of the translational support (0 without the support flange)";
equation
  if not useSupportR then
    phi_supportR = 0;
  end if;
  if not useSupportT then
    s_supportT = 0;
  end if;
end PartialElementaryRotationalToTranslational;
