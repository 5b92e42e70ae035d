within Modelica.Mechanics.Translational.Components;
model Spring "Linear spring (Hooke's law) with unstretched length s_rel0"
  extends Modelica.Mechanics.Translational.Interfaces.PartialCompliant;
  parameter SI.TranslationalSpringConstant c(final min=0, start=1) "Spring constant";
  parameter SI.Distance s_rel0 = 0 "Unstretched length";
equation
  f = c*(s_rel - s_rel0);
end Spring;
