within Modelica.Mechanics.Translational.Interfaces;
partial model PartialRelativeSensor "Sensor of a relative quantity between two flanges"
  extends Modelica.Icons.RectangularSensor;
  Flange_a flange_a "Left flange";
  Flange_b flange_b "Right flange";
equation
  0 = flange_a.f + flange_b.f;
end PartialRelativeSensor;
