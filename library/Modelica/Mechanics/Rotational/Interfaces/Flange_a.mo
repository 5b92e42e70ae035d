within Modelica.Mechanics.Rotational.Interfaces;
connector Flange_a "Rotational flange on the driving (left) side of a component"
  extends Flange;
end Flange_a;
