within Modelica.Mechanics.Translational.Examples;
model InitialConditions "Initial conditions on absolute (s, v) and on relative (s_rel, v_rel) variables"
  extends Modelica.Icons.Example;

  // System 1 (at rest): positions fixed on the masses. Starting from fixed2 at 1 m:
  // 1 + 2 (unstretched s2) + 3/2 (half of m3) = 4.5 m for m3.s, then
  // 4.5 + 3/2 + 4 (unstretched sd2) + 5/2 (half of m4) = 12.5 m for m4.s.
  Modelica.Mechanics.Translational.Components.Fixed fixed2(s0=1) "Anchor of system 1";
  Modelica.Mechanics.Translational.Components.Spring s2(s_rel0=2, c=1e3) "Spring of system 1";
  Modelica.Mechanics.Translational.Components.Mass m3(
    L=3,
    s(start=4.5, fixed=true),
    v(fixed=true),
    m=1) "First mass of system 1, position fixed at start";
  Modelica.Mechanics.Translational.Components.SpringDamper sd2(
    s_rel0=4,
    c=111,
    d=1) "Spring-damper of system 1";
  Modelica.Mechanics.Translational.Components.Mass m4(
    L=5,
    s(start=12.5, fixed=true),
    v(fixed=true),
    m=1) "Second mass of system 1, position fixed at start";

  // System 2 (not at rest): elongations fixed on the compliant elements instead
  // (s1.s_rel = 0.5 m against an unstretched 1 m, sd1.s_rel = 1 m).
  Modelica.Mechanics.Translational.Components.Fixed fixed1(s0=-1) "Anchor of system 2";
  Modelica.Mechanics.Translational.Components.Spring s1(
    s_rel0=1,
    c=1e3,
    s_rel(start=0.5, fixed=true)) "Spring of system 2, compressed at start";
  Modelica.Mechanics.Translational.Components.Mass m1(
    L=1,
    v(fixed=true),
    m=1) "First mass of system 2";
  Modelica.Mechanics.Translational.Components.SpringDamper sd1(
    s_rel0=1,
    c=111,
    s_rel(start=1, fixed=true),
    v_rel(fixed=true),
    d=1) "Spring-damper of system 2, elongation fixed at start";
  Modelica.Mechanics.Translational.Components.Mass m2(L=2, m=1) "Second mass of system 2";
equation
  connect(s2.flange_a, fixed2.flange);
  connect(m3.flange_a, s2.flange_b);
  connect(sd2.flange_a, m3.flange_b);
  connect(m4.flange_a, sd2.flange_b);
  connect(s1.flange_a, fixed1.flange);
  connect(m1.flange_a, s1.flange_b);
  connect(sd1.flange_a, m1.flange_b);
  connect(m2.flange_a, sd1.flange_b);
  annotation(experiment(StopTime=5.0, Interval=0.001),
    Documentation(info="<html><p>Two ways of giving initial conditions. In the first system the
positions of the masses are fixed such that the system starts at rest. In the second system the
elongations of the spring and of the spring-damper are fixed instead; the system is then not at
rest. A pure spring cannot use its elongation as a state, a spring-damper can.</p></html>"));
end InitialConditions;
