within PlanarMechanics.Examples;
model MotorDrivenCart "A DC motor with a gearbox drives a cart up a slope through a rolling wheel (Analog + Rotational + PlanarMechanics)"
  extends Modelica.Icons.Example;
  parameter SI.Voltage V = 24 "Supply voltage";
  parameter SI.Angle slope = 0.1 "Inclination of the track";
  inner PlanarMechanics.PlanarWorld planarWorld "Gravity g = {0, -9.81}";
  Modelica.Electrical.Analog.Sources.ConstantVoltage source(V=V) "Battery";
  Modelica.Electrical.Analog.Basic.Ground ground "Electrical ground";
  Modelica.Electrical.Analog.Basic.Resistor resistor(R=0.5) "Armature resistance";
  Modelica.Electrical.Analog.Basic.Inductor inductor(L=0.01, i(fixed=true, start=0)) "Armature inductance";
  Modelica.Electrical.Analog.Basic.RotationalEMF emf(k=0.1) "Motor: torque 0.1 N.m/A";
  Modelica.Mechanics.Rotational.Components.Inertia rotor(
    J=1e-3, phi(fixed=true, start=0), w(fixed=true, start=0)) "Rotor inertia";
  Modelica.Mechanics.Rotational.Components.IdealGear gear(ratio=10) "Gearbox 10:1";
  Modelica.Mechanics.Rotational.Components.Inertia axle(J=2e-3) "Wheel axle";
  Modelica.Mechanics.Rotational.Components.IdealRollingWheel wheel(radius=0.1) "Wheel on the track";
  PlanarMechanics.Parts.Fixed track(phi=slope) "Track, inclined by slope";
  PlanarMechanics.Joints.Prismatic guide(r={1, 0}, useFlange=true) "The cart moves along the track";
  PlanarMechanics.Parts.Body cart(m=20, I=1) "Cart";
equation
  connect(source.p, resistor.p);
  connect(resistor.n, inductor.p);
  connect(inductor.n, emf.p);
  connect(emf.n, source.n);
  connect(source.n, ground.p);
  connect(emf.flange, rotor.flange_a);
  connect(rotor.flange_b, gear.flange_a);
  connect(gear.flange_b, axle.flange_a);
  connect(axle.flange_b, wheel.flangeR);
  connect(wheel.flangeT, guide.flange_a);
  connect(track.frame, guide.frame_a);
  connect(guide.frame_b, cart.frame_a);
  annotation(experiment(StopTime=3, Interval=0.01),
    Documentation(info="<html><p>The electrical energy from the battery, &int; V i dt, goes
into the resistor's heat &int; R i<sup>2</sup> dt, the inductor's L i<sup>2</sup>/2, the kinetic
energy of the rotor, the axle and the cart, and the cart's potential energy m g s sin(slope).</p></html>"));
end MotorDrivenCart;
