within Modelica.Mechanics.Rotational.Sensors;
model AccSensor "Absolute angular acceleration of a flange as output signal"
  extends Modelica.Mechanics.Rotational.Interfaces.PartialAbsoluteSensor;
  SI.AngularVelocity w "Absolute angular velocity of the flange";
  Modelica.Blocks.Interfaces.RealOutput a(unit="rad/s2") "Absolute angular acceleration of the flange";
equation
  w = der(flange.phi);
  a = der(w);
end AccSensor;
