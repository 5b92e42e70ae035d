within Modelica.Mechanics.Translational.Interfaces;
connector Flange_b "Translational flange on the right (positive axis) side of a component"
  extends Flange;
end Flange_b;
