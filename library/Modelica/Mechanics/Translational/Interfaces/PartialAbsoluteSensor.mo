within Modelica.Mechanics.Translational.Interfaces;
partial model PartialAbsoluteSensor "Sensor of an absolute quantity of one flange (takes no force)"
  extends Modelica.Icons.RectangularSensor;
  Flange_a flange "Measured flange";
equation
  0 = flange.f;
end PartialAbsoluteSensor;
