within Modelica.Electrical.Analog.Basic;
model RotationalEMF "Ideal electromechanical converter between an electrical branch and a rotating shaft"
  parameter Boolean useSupport = false "If true, the support flange exists; else the housing is fixed"
    annotation(Evaluate=true, HideResult=true);
  parameter SI.ElectricalTorqueConstant k(start=1) "Torque per current (= back-EMF per angular velocity)";
  SI.Voltage v "Voltage p.v - n.v";
  SI.Current i "Current from p to n";
  SI.Angle phi "Angle of the flange relative to the support";
  SI.AngularVelocity w "Angular velocity of the flange relative to the support";
  SI.Torque tau "Torque on the flange (flange.tau)";
  SI.Torque tauElectrical "Torque produced by the current (= -tau)";
  Interfaces.PositivePin p "Positive pin";
  Interfaces.NegativePin n "Negative pin";
  Modelica.Mechanics.Rotational.Interfaces.Flange_b flange "Shaft";
  Modelica.Mechanics.Rotational.Interfaces.Support support if useSupport "Optional housing";
protected
  Modelica.Mechanics.Rotational.Components.Fixed fixed if not useSupport "Fixed housing without a support flange";
  Modelica.Mechanics.Rotational.Interfaces.InternalSupport internalSupport(tau=-tau)
    "Housing seen from the equations: the reaction torque -tau goes to it";
equation
  // electrical branch: voltage and a current that passes through
  v = p.v - n.v;
  p.i + n.i = 0;
  i = p.i;
  // kinematics relative to the housing
  phi = flange.phi - internalSupport.phi;
  w = der(phi);
  // induced voltage proportional to the speed
  v = k*w;
  // torque on the flange from the current; electrical power v*i equals mechanical power -tau*w
  tau = -k*i;
  tauElectrical = -tau;
  flange.tau = tau;
  connect(internalSupport.flange, support);
  connect(internalSupport.flange, fixed.flange);
end RotationalEMF;
