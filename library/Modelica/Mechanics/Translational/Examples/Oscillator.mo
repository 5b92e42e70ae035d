within Modelica.Mechanics.Translational.Examples;
model Oscillator "Sine-forced spring-mass oscillator, without and with a damper"
  extends Modelica.Icons.Example;

  // Undamped eigenfrequency omega = sqrt(c/m) = 100 rad/s; the forcing frequency
  // 15.9155 Hz is 2*pi*15.9155 = 100 rad/s, so system 1 is driven at resonance and its
  // amplitude grows linearly in time, while the damper of system 2 bounds the amplitude.
  // Both masses start at rest in the equilibrium s = s0 - s_rel0 - L/2 = -0.5 m.
  Modelica.Mechanics.Translational.Components.Mass mass1(
    L=1,
    s(start=-0.5, fixed=true),
    v(start=0, fixed=true),
    m=1) "Undamped mass";
  Modelica.Mechanics.Translational.Components.Spring spring1(s_rel0=1, c=10000) "Spring of system 1";
  Modelica.Mechanics.Translational.Components.Fixed fixed1(s0=1) "Anchor of system 1";
  Modelica.Mechanics.Translational.Sources.Force force1 "Driving force of system 1";
  Modelica.Blocks.Sources.Sine sine1(f=15.9155) "Force signal at the resonance frequency";
  Modelica.Mechanics.Translational.Components.Mass mass2(
    L=1,
    s(start=-0.5, fixed=true),
    v(start=0, fixed=true),
    m=1) "Damped mass";
  Modelica.Mechanics.Translational.Components.Spring spring2(s_rel0=1, c=10000) "Spring of system 2";
  Modelica.Mechanics.Translational.Components.Fixed fixed2(s0=1) "Anchor of system 2";
  Modelica.Mechanics.Translational.Sources.Force force2 "Driving force of system 2";
  Modelica.Blocks.Sources.Sine sine2(f=15.9155) "Force signal at the resonance frequency";
  Modelica.Mechanics.Translational.Components.Damper damper1(d=10) "Damper parallel to spring2";
equation
  connect(sine1.y, force1.f);
  connect(force1.flange, mass1.flange_a);
  connect(mass1.flange_b, spring1.flange_a);
  connect(spring1.flange_b, fixed1.flange);
  connect(sine2.y, force2.f);
  connect(force2.flange, mass2.flange_a);
  connect(mass2.flange_b, spring2.flange_a);
  connect(spring2.flange_a, damper1.flange_a);
  connect(damper1.flange_b, spring2.flange_b);
  connect(spring2.flange_b, fixed2.flange);
  annotation(experiment(StopTime=1.0, Interval=0.001),
    Documentation(info="<html><p>A mass on a spring is a mechanical oscillator with the resonance
frequency omega = sqrt(c/m). Excited at that frequency without damping, its amplitude grows without
bound; with a damper it stays bounded. The masses start at rest in their equilibrium position
(s(start=-0.5, fixed=true), v(start=0, fixed=true)).</p></html>"));
end Oscillator;
