within Modelica.Mechanics.Rotational.Interfaces;
connector Flange_b "Rotational flange on the driven (right) side of a component"
  extends Flange;
end Flange_b;
