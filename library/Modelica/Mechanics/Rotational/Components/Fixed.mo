within Modelica.Mechanics.Rotational.Components;
model Fixed "Flange fixed at the angle phi0"
  parameter SI.Angle phi0 = 0 "Angle of the fixed flange";
  Modelica.Mechanics.Rotational.Interfaces.Flange_b flange "Fixed flange";
equation
  flange.phi = phi0;
end Fixed;
