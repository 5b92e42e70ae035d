within Modelica.Mechanics.Rotational.Interfaces;
partial model PartialAbsoluteSensor "Sensor of an absolute quantity of one flange (takes no torque)"
  extends Modelica.Icons.RoundSensor;
  Flange_a flange "Measured flange";
equation
  0 = flange.tau;
end PartialAbsoluteSensor;
