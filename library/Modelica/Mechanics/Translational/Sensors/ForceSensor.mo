within Modelica.Mechanics.Translational.Sensors;
model ForceSensor "Force transmitted from flange_a to flange_b as output signal (ideal, zero length)"
  extends Modelica.Mechanics.Translational.Interfaces.PartialRelativeSensor;
  Modelica.Blocks.Interfaces.RealOutput f(unit="N") "Force in the cut (= flange_a.f)";
equation
  flange_a.s = flange_b.s;
  flange_a.f = f;
end ForceSensor;
