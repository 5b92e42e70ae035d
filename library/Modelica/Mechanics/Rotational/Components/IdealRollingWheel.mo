within Modelica.Mechanics.Rotational.Components;
model IdealRollingWheel "Ideal massless wheel rolling without slip: rotation to translation"
  extends Modelica.Mechanics.Rotational.Interfaces.PartialElementaryRotationalToTranslational;
  parameter SI.Distance radius(start=0.3) "Radius of the wheel";
equation
  // rolling without slip: the contact point advances by the arc length of the turned angle
  radius*(flangeR.phi - phi_supportR) = flangeT.s - s_supportT;
  // massless and lossless: the power entering at flangeR leaves at flangeT
  flangeR.tau + radius*flangeT.f = 0;
end IdealRollingWheel;
