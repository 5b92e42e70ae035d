within Modelica.Mechanics.Translational.Sensors;
model PowerSensor "Power transmitted from flange_a to flange_b as output signal"
  extends Modelica.Mechanics.Translational.Interfaces.PartialRelativeSensor;
  Modelica.Blocks.Interfaces.RealOutput power(unit="W") "Power flowing through the sensor";
equation
  flange_a.s = flange_b.s;
  power = flange_a.f*der(flange_a.s);
end PowerSensor;
