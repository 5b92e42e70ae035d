within Modelica.Mechanics.Translational.Sensors;
model MultiSensor "Force, velocity and power in the cut between flange_a and flange_b"
  extends Modelica.Mechanics.Translational.Interfaces.PartialRelativeSensor;
  Modelica.Blocks.Interfaces.RealOutput power(unit="W") "Power flowing through the sensor";
  Modelica.Blocks.Interfaces.RealOutput f(unit="N") "Force in the cut (= flange_a.f)";
  Modelica.Blocks.Interfaces.RealOutput v(unit="m/s") "Absolute velocity of the flanges";
equation
  flange_a.s = flange_b.s;
  f = flange_a.f;
  v = der(flange_a.s);
  power = f*v;
end MultiSensor;
