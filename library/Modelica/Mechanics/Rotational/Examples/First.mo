within Modelica.Mechanics.Rotational.Examples;
model First "Simple drive train: motor inertia, gear, elastic shaft, load, bearing damping"
  extends Modelica.Icons.Example;
  // Parameters derived from the reference result: the reduced model
  //   (Jmotor*ratio^2 + J2)*der(w2) = ratio*tau(t) - c*(phi2 - phi3) - damping*w2,
  //   Jload*der(w3) = c*(phi2 - phi3),  tau(t) = amplitude*sin(2*pi*f*t), all start values 0,
  // with amplitude = 10 N.m, f = 5 Hz, Jmotor = 0.1 kg.m2, ratio = 10, J2 = 2 kg.m2,
  // c = 1e4 N.m/rad, Jload = 2 kg.m2, damping = 10 N.m.s/rad reproduces damper.phi_rel (= -phi2),
  // damper.w_rel, inertia3.phi and inertia3.w to about 4e-4 of their ranges.
  // The sign of damper.phi_rel (opposite to inertia3.phi) shows that the damper goes from
  // inertia2 (flange_a) to the fixed housing (flange_b).
  parameter SI.Torque amplitude = 10 "Amplitude of the driving torque";
  parameter SI.Frequency f = 5 "Frequency of the driving torque";
  parameter SI.Inertia Jmotor(min=0) = 0.1 "Motor inertia";
  parameter SI.Inertia Jload(min=0) = 2 "Load inertia";
  parameter Real ratio = 10 "Gear ratio";
  parameter Real damping = 10 "Damping in the bearing of the gear";

  Modelica.Mechanics.Rotational.Components.Fixed fixed "Housing";
  Modelica.Mechanics.Rotational.Sources.Torque torque(useSupport=true) "Motor torque, reacting on the housing";
  Modelica.Mechanics.Rotational.Components.Inertia inertia1(J=Jmotor) "Motor inertia";
  Modelica.Mechanics.Rotational.Components.IdealGear idealGear(ratio=ratio, useSupport=true) "Gear mounted on the housing";
  Modelica.Mechanics.Rotational.Components.Inertia inertia2(
    J=2,
    phi(fixed=true, start=0),
    w(fixed=true, start=0)) "Gear output inertia";
  Modelica.Mechanics.Rotational.Components.Spring spring(c=1.e4, phi_rel(fixed=true)) "Elastic output shaft";
  Modelica.Mechanics.Rotational.Components.Inertia inertia3(J=Jload, w(fixed=true)) "Load inertia";
  Modelica.Mechanics.Rotational.Components.Damper damper(d=damping) "Bearing friction of the gear output";
  Modelica.Blocks.Sources.Sine sine(amplitude=amplitude, f=f) "Motor torque signal";
equation
  connect(sine.y, torque.tau);
  connect(torque.support, fixed.flange);
  connect(torque.flange, inertia1.flange_a);
  connect(inertia1.flange_b, idealGear.flange_a);
  connect(idealGear.support, fixed.flange);
  connect(idealGear.flange_b, inertia2.flange_a);
  connect(inertia2.flange_b, spring.flange_a);
  connect(spring.flange_b, inertia3.flange_a);
  connect(inertia2.flange_b, damper.flange_a);
  connect(damper.flange_b, fixed.flange);
  annotation(experiment(StopTime=1.0, Interval=0.001),
    Documentation(info="<html><p>A sinusoidal motor torque drives a load through an ideal gear and an
elastic shaft. The torque source and the gear are mounted on the housing (useSupport = true), so
their reaction torques go to the fixed flange.</p></html>"));
end First;
