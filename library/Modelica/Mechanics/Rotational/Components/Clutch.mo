within Modelica.Mechanics.Rotational.Components;
model Clutch "Clutch with Coulomb friction whose normal force is an input signal"
  extends Modelica.Mechanics.Rotational.Interfaces.PartialCompliantWithRelativeStates;
  parameter Real mu_pos[:, 2] = [0, 0.5]
    "Sliding friction coefficient [1] (column 2) over w_rel [rad/s] (column 1, >= 0, increasing)";
  parameter Modelica.Blocks.Types.Smoothness smoothness = Modelica.Blocks.Types.Smoothness.LinearSegments
    "Interpolation in mu_pos (only LinearSegments here)";
  parameter Real peak(final min=1) = 1 "Static friction over sliding friction at rest (mu0_max = peak*mu_pos[1, 2])";
  parameter Real cgeo(final min=0) = 1 "Geometry constant: friction torque over (mu*normal force), the effective radius";
  parameter SI.Force fn_max(final min=0, start=1) "Normal force at f_normalized = 1";
  extends Modelica.Mechanics.Rotational.Interfaces.PartialFriction;
  extends Modelica.Thermal.HeatTransfer.Interfaces.PartialElementaryConditionalHeatPortWithoutT;
  Real mu "Friction coefficient";
  SI.Force fn "Normal force (= fn_max*f_normalized)";
  Modelica.Blocks.Interfaces.RealInput f_normalized
    "Normalized normal force, 0..1 (engaged while > 0)";
protected
  final parameter Real mu0 = Modelica.Math.Vectors.interpolate(mu_pos[:, 1], mu_pos[:, 2], 0)
    "Sliding friction coefficient at w_rel = 0";
  Real table_signs[2] "Signs for the table look-up: [of w_rel, of mu] (the table is for w_rel >= 0)";
equation
  assert(smoothness == Modelica.Blocks.Types.Smoothness.LinearSegments,
    "Clutch: only smoothness = LinearSegments is supported by this library");
  // the friction surfaces move with the flanges
  w_relfric = w_rel;
  a_relfric = a_rel;
  // normal force; without it the plates are apart
  fn = fn_max*f_normalized;
  free = fn <= 0;
  // friction torques at rest: sliding (mu0) and static (peak*mu0)
  tau0 = mu0*cgeo*fn;
  tau0_max = peak*tau0;
  // the table holds mu(|w_rel|) for forward sliding; backward sliding mirrors it. While
  // breaking away the direction is the one of the break-away, else the one of the last mode.
  table_signs = if startForward then {1, 1}
    elseif startBackward then {1, -1}
    elseif pre(mode) == Forward then {1, 1}
    else {-1, -1};
  mu = table_signs[2]*Modelica.Math.Vectors.interpolate(mu_pos[:, 1], mu_pos[:, 2], table_signs[1]*w_rel);
  // transmitted torque: stuck, whatever holds the flanges together (sa); sliding, Coulomb
  tau = if locked then sa*unitTorque elseif free then 0 else mu*cgeo*fn;
  // the friction power is turned into heat
  lossPower = tau*w_relfric;
end Clutch;
