within Modelica.Mechanics.Translational.Interfaces;
connector Flange_a "Translational flange on the left (negative axis) side of a component"
  extends Flange;
end Flange_a;
