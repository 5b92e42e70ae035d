within Modelica.Mechanics.Rotational.Sensors;
model PowerSensor "Power transmitted from flange_a to flange_b as output signal"
  extends Modelica.Mechanics.Rotational.Interfaces.PartialRelativeSensor;
  Modelica.Blocks.Interfaces.RealOutput power(unit="W") "Power flowing through the sensor";
equation
  flange_a.phi = flange_b.phi;
  power = flange_a.tau*der(flange_a.phi);
end PowerSensor;
