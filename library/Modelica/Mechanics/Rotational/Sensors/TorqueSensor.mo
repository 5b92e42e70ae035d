within Modelica.Mechanics.Rotational.Sensors;
model TorqueSensor "Torque transmitted from flange_a to flange_b as output signal (ideal, rigid)"
  extends Modelica.Mechanics.Rotational.Interfaces.PartialRelativeSensor;
  Modelica.Blocks.Interfaces.RealOutput tau(unit="N.m") "Torque in the cut (= flange_a.tau)";
equation
  flange_a.phi = flange_b.phi;
  flange_a.tau = tau;
end TorqueSensor;
