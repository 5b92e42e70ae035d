within Modelica.Mechanics.Translational.Examples;
model Accelerate "A mass driven by a prescribed constant acceleration"
  extends Modelica.Icons.Example;
  // Reference result: accelerate.v = t and accelerate.s = t^2/2, i.e. a constant acceleration of
  // 1 m/s2 from rest at s = 0 (the start values fixed inside Sources.Accelerate).
  Modelica.Blocks.Sources.Constant constantAcc(k=1) "Demanded acceleration, m/s2";
  Modelica.Mechanics.Translational.Sources.Accelerate accelerate "Acceleration source";
  Modelica.Mechanics.Translational.Components.Mass mass(m=1, L=1) "Driven mass";
equation
  connect(constantAcc.y, accelerate.a_ref);
  connect(accelerate.flange, mass.flange_a);
  annotation(experiment(StopTime=1.0, Interval=0.001),
    Documentation(info="<html><p>The source prescribes the motion of the flange; the mass only
adds a reaction force, which the source supplies.</p></html>"));
end Accelerate;
