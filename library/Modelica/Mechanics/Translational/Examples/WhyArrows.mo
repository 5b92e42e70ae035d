within Modelica.Mechanics.Translational.Examples;
model WhyArrows "Why all flange axes should point the same way"
  extends Modelica.Icons.Example;

  // Rigid part: rods read by position sensors (no dynamics).
  // rod1 and rod2 point in axis direction: rod2.flange_b is 2 m from fixed.flange.
  // rod3 is drawn flipped; to reach the same point it must have the length L = -1 m,
  // so rod3.flange_a is also at 2 m. positionSensor2 and positionSensor3 both read 2 m.
  Modelica.Mechanics.Translational.Components.Fixed fixed(s0=0) "Origin of the rod chain";
  Modelica.Mechanics.Translational.Components.Rod rod1(L=1) "Rod in axis direction";
  Modelica.Mechanics.Translational.Components.Rod rod2(L=1) "Rod in axis direction";
  Modelica.Mechanics.Translational.Components.Rod rod3(L=-1) "Flipped rod: negative length";
  Modelica.Mechanics.Translational.Sensors.PositionSensor positionSensor1 "Reads 1 m";
  Modelica.Mechanics.Translational.Sensors.PositionSensor positionSensor2 "Reads 2 m";
  Modelica.Mechanics.Translational.Sensors.PositionSensor positionSensor3 "Reads 2 m";

  // Two equal spring-mass oscillators. The second spring is flipped (its flange_b is at the
  // fixed point), which is only equivalent with a negative unstretched length.
  // Parameters derived from the reference result (mass1.s, mass1.v, inertia2.s, inertia2.v are
  // identical): a least-squares fit of der(v) = k0 + k1*s + k2*v over the whole trajectory gives
  // k0 = -9.900, k1 = -11.000, k2 = 0 (undamped). With m = 1 kg this means c = 11 N/m and an
  // equilibrium at s = -0.9 m, from s(0) = 0, v(0) = 0. With L = 1 m and |s_rel0| = 1 m the
  // equilibrium of the centre is s0 + |s_rel0| + L/2 = -0.9 m, hence s0 = -2.4 m.
  Modelica.Mechanics.Translational.Components.Fixed fixed1(s0=-2.4) "Anchor of spring1";
  Modelica.Mechanics.Translational.Components.Spring spring1(c=11, s_rel0=1) "Spring in axis direction";
  Modelica.Mechanics.Translational.Components.Mass mass1(
    m=1,
    L=1,
    s(fixed=true, start=0),
    v(fixed=true, start=0)) "Mass on spring1";
  Modelica.Mechanics.Translational.Components.Fixed fixed2(s0=-2.4) "Anchor of spring2";
  Modelica.Mechanics.Translational.Components.Spring spring2(c=11, s_rel0=-1) "Flipped spring";
  Modelica.Mechanics.Translational.Components.Mass inertia2(
    m=1,
    L=1,
    s(fixed=true, start=0),
    v(fixed=true, start=0)) "Mass on spring2; moves exactly like mass1";
equation
  connect(fixed.flange, rod1.flange_a);
  connect(rod1.flange_b, rod2.flange_a);
  connect(rod1.flange_b, rod3.flange_b);
  connect(rod1.flange_b, positionSensor1.flange);
  connect(rod2.flange_b, positionSensor2.flange);
  connect(rod3.flange_a, positionSensor3.flange);
  connect(fixed1.flange, spring1.flange_a);
  connect(spring1.flange_b, mass1.flange_a);
  connect(spring2.flange_b, fixed2.flange);
  connect(spring2.flange_a, inertia2.flange_a);
  annotation(experiment(StopTime=1.0, Interval=0.001),
    Documentation(info="<html><p>Positions of all flanges are measured on one common axis. If a
component is drawn flipped, its lengths (rod length, unstretched spring length) have to be given
with a negative sign to describe the same geometry. Drawing every component with its axis in the
same direction avoids such surprises.</p></html>"));
end WhyArrows;
