within Modelica.Mechanics.Translational.Examples;
model Damper "Damper, spring with damper in parallel, and SpringDamper between a mass and a fixed point"
  extends Modelica.Icons.Example;

  // Three equal masses start at s = 3 m with v = 10 m/s towards a wall at s0 = 4.5 m.
  // System 1: a pure damper; system 2: a spring and a damper in parallel; system 3: the
  // same as system 2 in one SpringDamper. Systems 2 and 3 must move identically.
  Modelica.Mechanics.Translational.Components.Mass mass1(
    L=1,
    s(start=3, fixed=true),
    v(start=10, fixed=true),
    m=1) "Mass braked by a damper";
  Modelica.Mechanics.Translational.Components.Damper damper1(d=25) "Damper to the wall";
  Modelica.Mechanics.Translational.Components.Fixed fixed1(s0=4.5) "Wall of system 1";
  Modelica.Mechanics.Translational.Components.Mass mass2(
    L=1,
    s(start=3, fixed=true),
    v(start=10, fixed=true),
    m=1) "Mass on a spring and a damper in parallel";
  Modelica.Mechanics.Translational.Components.Damper damper2(d=25) "Damper parallel to spring2";
  Modelica.Mechanics.Translational.Components.Fixed fixed2(s0=4.5) "Wall of system 2";
  Modelica.Mechanics.Translational.Components.Mass mass3(
    L=1,
    s(start=3, fixed=true),
    v(start=10, fixed=true),
    m=1) "Mass on a SpringDamper";
  Modelica.Mechanics.Translational.Components.Fixed fixed3(s0=4.5) "Wall of system 3";
  Modelica.Mechanics.Translational.Components.Spring spring2(s_rel0=1, c=1) "Spring parallel to damper2";
  Modelica.Mechanics.Translational.Components.SpringDamper springDamper3(
    s_rel0=1,
    d=25,
    c=1) "Spring and damper of system 2 in one component";
equation
  connect(mass1.flange_b, damper1.flange_a);
  connect(damper1.flange_b, fixed1.flange);
  connect(mass2.flange_b, damper2.flange_a);
  connect(damper2.flange_b, spring2.flange_b);
  connect(damper2.flange_a, spring2.flange_a);
  connect(damper2.flange_b, fixed2.flange);
  connect(mass3.flange_b, springDamper3.flange_a);
  connect(springDamper3.flange_b, fixed3.flange);
  annotation(experiment(StopTime=1.0, Interval=0.001),
    Documentation(info="<html><p>A moving mass is stopped by a damper, by a spring and a damper in
parallel, and by a SpringDamper. The last two systems describe the same physics and give the same
motion.</p></html>"));
end Damper;
