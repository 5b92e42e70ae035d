within Modelica.Mechanics.Translational.Interfaces;
partial model PartialCompliant "Massless element transmitting a force f between two flanges"
  extends PartialTwoFlanges;
  SI.Position s_rel(start=0) "Elongation (= flange_b.s - flange_a.s)";
  SI.Force f "Force through the element, positive when it pushes the flanges apart";
equation
  s_rel = flange_b.s - flange_a.s;
  flange_b.f = f;
  flange_a.f = -f;
end PartialCompliant;
