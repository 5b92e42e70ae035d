within Modelica.Mechanics.Translational.Components;
model Fixed "Flange fixed at position s0"
  parameter SI.Position s0 = 0 "Position of the fixed flange";
  Modelica.Mechanics.Translational.Interfaces.Flange_b flange "Fixed flange";
equation
  flange.s = s0;
end Fixed;
