within Modelica.Mechanics.Rotational.Components;
model IdealGearR2T "Ideal massless gear turning rotation into translation (rack and pinion, spindle)"
  extends Modelica.Mechanics.Rotational.Interfaces.PartialElementaryRotationalToTranslational;
  parameter Real ratio(final unit="rad/m", start=1) "Transmission ratio: rotation angle per travelled length";
equation
  // kinematics: the angle turned relative to the rotational support is ratio times the
  // way travelled relative to the translational support
  flangeR.phi - phi_supportR = ratio*(flangeT.s - s_supportT);
  // massless and lossless: the power entering at flangeR leaves at flangeT
  0 = ratio*flangeR.tau + flangeT.f;
end IdealGearR2T;
