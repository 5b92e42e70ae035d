within Modelica.Mechanics.Rotational.Sensors;
model AngleSensor "Absolute angle of a flange as output signal"
  extends Modelica.Mechanics.Rotational.Interfaces.PartialAbsoluteSensor;
  Modelica.Blocks.Interfaces.RealOutput phi(unit="rad", displayUnit="deg") "Absolute angle of the flange";
equation
  phi = flange.phi;
end AngleSensor;
