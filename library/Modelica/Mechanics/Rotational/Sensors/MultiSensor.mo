within Modelica.Mechanics.Rotational.Sensors;
model MultiSensor "Torque, angular velocity and power in the cut between flange_a and flange_b"
  extends Modelica.Mechanics.Rotational.Interfaces.PartialRelativeSensor;
  Modelica.Blocks.Interfaces.RealOutput power(unit="W") "Power flowing through the sensor";
  Modelica.Blocks.Interfaces.RealOutput w(unit="rad/s") "Absolute angular velocity of the flanges";
  Modelica.Blocks.Interfaces.RealOutput tau(unit="N.m") "Torque in the cut (= flange_a.tau)";
equation
  flange_a.phi = flange_b.phi;
  w = der(flange_a.phi);
  tau = flange_a.tau;
  power = tau*w;
end MultiSensor;
