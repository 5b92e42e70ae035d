within Modelica.Mechanics.Translational.Interfaces;
partial model PartialRigid "Rigid body of length L between two translational flanges"
  extends PartialTwoFlanges;
  SI.Position s "Position of the centre of the component (midway between the flanges)";
  parameter SI.Length L(start=0) "Length of the component (= flange_b.s - flange_a.s)";
equation
  flange_a.s = s - L/2;
  flange_b.s = s + L/2;
end PartialRigid;
