within Modelica.Mechanics.Rotational.Interfaces;
partial model PartialRelativeSensor "Sensor of a relative quantity between two flanges"
  extends Modelica.Icons.RoundSensor;
  Flange_a flange_a "Driving flange";
  Flange_b flange_b "Driven flange";
equation
  0 = flange_a.tau + flange_b.tau;
end PartialRelativeSensor;
