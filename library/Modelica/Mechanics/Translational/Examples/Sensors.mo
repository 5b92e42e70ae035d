within Modelica.Mechanics.Translational.Examples;
model Sensors "Force, position, speed, acceleration and multi sensors on a sine-forced mass"
  extends Modelica.Icons.Example;

  Modelica.Mechanics.Translational.Sensors.ForceSensor forceSensor "Force into the chain";
  Modelica.Mechanics.Translational.Sensors.MultiSensor multiSensor "Force, velocity and power at flange_a of the mass";
  Modelica.Mechanics.Translational.Sensors.SpeedSensor speedSensor1 "Velocity of the mass";
  Modelica.Mechanics.Translational.Sensors.PositionSensor positionSensor1 "Position of mass.flange_a";
  Modelica.Mechanics.Translational.Sensors.AccSensor accSensor1 "Acceleration of the mass";
  Modelica.Mechanics.Translational.Sensors.PositionSensor positionSensor2 "Position of mass.flange_b (L further)";
  Modelica.Mechanics.Translational.Components.Mass mass(
    L=1,
    s(fixed=true),
    v(fixed=true),
    m=1) "Free mass driven by the force";
  Modelica.Mechanics.Translational.Sources.Force force "Force source";
  Modelica.Blocks.Sources.Sine sineForce(amplitude=10, f=4) "Force signal";
equation
  connect(sineForce.y, force.f);
  connect(forceSensor.flange_a, force.flange);
  connect(forceSensor.flange_b, multiSensor.flange_a);
  connect(multiSensor.flange_b, mass.flange_a);
  connect(mass.flange_a, positionSensor1.flange);
  connect(mass.flange_a, speedSensor1.flange);
  connect(mass.flange_a, accSensor1.flange);
  connect(mass.flange_b, positionSensor2.flange);
  annotation(experiment(StopTime=1.0, Interval=0.001),
    Documentation(info="<html><p>The measured velocity and acceleration do not depend on the flange
a sensor is attached to; the measured position does (flange_a and flange_b of the mass are the
length L apart): compare positionSensor1.s, positionSensor2.s and mass.s.</p></html>"));
end Sensors;
