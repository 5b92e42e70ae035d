within Modelica.Mechanics.Rotational.Components;
model Spring "Linear torsional spring"
  extends Modelica.Mechanics.Rotational.Interfaces.PartialCompliant;
  parameter SI.RotationalSpringConstant c(final min=0, start=1.0e5) "Torsional spring constant";
  parameter SI.Angle phi_rel0 = 0 "Relative angle at which the spring is unloaded";
equation
  tau = c*(phi_rel - phi_rel0);
end Spring;
