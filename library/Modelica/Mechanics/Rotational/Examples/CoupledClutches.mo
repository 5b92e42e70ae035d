within Modelica.Mechanics.Rotational.Examples;
model CoupledClutches "Four inertias coupled by three clutches that engage one after the other"
  extends Modelica.Icons.Example;
  parameter SI.Frequency f = 0.2 "Frequency of the normal force of clutch1";
  parameter SI.Time T2 = 0.4 "Time at which clutch2 engages";
  parameter SI.Time T3 = 0.9 "Time at which clutch3 engages";
  Modelica.Mechanics.Rotational.Components.Inertia J1(J=1, phi(fixed=true, start=0),
    w(start=10, fixed=true)) "Driven inertia, spinning at 10 rad/s at t = 0";
  Modelica.Mechanics.Rotational.Sources.Torque torque(useSupport=true) "Driving torque on J1";
  Modelica.Mechanics.Rotational.Components.Clutch clutch1(peak=1.1, fn_max=20) "Clutch between J1 and J2";
  Modelica.Blocks.Sources.Sine sin1(amplitude=10, f=5) "Driving torque, 10 N.m at 5 Hz";
  Modelica.Blocks.Sources.Step step1(startTime=T2) "Engages clutch2 at T2";
  Modelica.Mechanics.Rotational.Components.Inertia J2(J=1, phi(fixed=true, start=0),
    w(fixed=true, start=0)) "Second inertia, at rest";
  Modelica.Mechanics.Rotational.Components.Clutch clutch2(peak=1.1, fn_max=20) "Clutch between J2 and J3";
  Modelica.Mechanics.Rotational.Components.Inertia J3(J=1, phi(fixed=true, start=0),
    w(fixed=true, start=0)) "Third inertia, at rest";
  Modelica.Mechanics.Rotational.Components.Clutch clutch3(peak=1.1, fn_max=20) "Clutch between J3 and J4";
  Modelica.Mechanics.Rotational.Components.Inertia J4(J=1, phi(fixed=true, start=0),
    w(fixed=true, start=0)) "Fourth inertia, at rest";
  Modelica.Blocks.Sources.Sine sin2(amplitude=1, f=f, phase=1.570796326794897)
    "Normal force of clutch1: a cosine, engaged until t = 1.25 s";
  Modelica.Blocks.Sources.Step step2(startTime=T3) "Engages clutch3 at T3";
  Modelica.Mechanics.Rotational.Components.Fixed fixed "Housing of the torque source";
equation
  connect(torque.flange, J1.flange_a);
  connect(J1.flange_b, clutch1.flange_a);
  connect(clutch1.flange_b, J2.flange_a);
  connect(J2.flange_b, clutch2.flange_a);
  connect(clutch2.flange_b, J3.flange_a);
  connect(J3.flange_b, clutch3.flange_a);
  connect(clutch3.flange_b, J4.flange_a);
  connect(sin1.y, torque.tau);
  connect(sin2.y, clutch1.f_normalized);
  connect(step1.y, clutch2.f_normalized);
  connect(step2.y, clutch3.f_normalized);
  connect(fixed.flange, torque.support);
  annotation(experiment(StopTime=1.5, Interval=0.001),
    Documentation(info="<html><p>J1 spins at 10 rad/s; clutch1 is engaged from the start and drags J2
along until they stick, clutch2 engages at 0.4 s, clutch3 at 0.9 s; clutch1 opens when its
cosine normal force becomes negative at 1.25 s.</p></html>"));
end CoupledClutches;
