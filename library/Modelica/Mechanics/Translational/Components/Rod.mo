within Modelica.Mechanics.Translational.Components;
model Rod "Massless rigid rod of length L"
  extends Modelica.Mechanics.Translational.Interfaces.PartialRigid;
equation
  // no mass: the forces at both ends balance
  0 = flange_a.f + flange_b.f;
end Rod;
