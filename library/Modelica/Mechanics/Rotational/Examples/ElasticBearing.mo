within Modelica.Mechanics.Rotational.Examples;
model ElasticBearing "Drive whose gear and motor housing is elastically mounted (use of the support flange)"
  extends Modelica.Icons.Example;
  Modelica.Mechanics.Rotational.Components.Inertia shaft(J=1, phi(fixed=true, start=0),
    w(fixed=true, start=0)) "Motor shaft";
  Modelica.Mechanics.Rotational.Components.Inertia load(J=50, w(fixed=true, start=0)) "Load";
  Modelica.Mechanics.Rotational.Components.Spring spring(c=1e3, phi_rel(fixed=true))
    "Elastic shaft between gear and load";
  Modelica.Mechanics.Rotational.Components.Fixed fixed "Ground";
  Modelica.Mechanics.Rotational.Components.SpringDamper springDamper(c=1e5, d=5,
    phi_rel(fixed=true), w_rel(fixed=true, nominal=1e-4)) "Elastic bearing of the housing";
  Modelica.Mechanics.Rotational.Sources.Torque torque(useSupport=true)
    "Motor torque, reacting on the ground";
  Modelica.Blocks.Sources.Ramp ramp(duration=5, height=100) "Motor torque: 0 to 100 N.m in 5 s";
  Modelica.Mechanics.Rotational.Components.IdealGear idealGear(ratio=3, useSupport=true)
    "Gear whose reaction torque acts on the housing";
  Modelica.Mechanics.Rotational.Components.Inertia housing(J=5) "Housing of the gear";
  Modelica.Mechanics.Rotational.Sensors.MultiSensor multiSensor
    "Torque, speed and power through the bearing";
equation
  // drive line: motor torque, shaft, gear, elastic shaft, load
  connect(ramp.y, torque.tau);
  connect(torque.flange, shaft.flange_a);
  connect(shaft.flange_b, idealGear.flange_a);
  connect(idealGear.flange_b, spring.flange_a);
  connect(spring.flange_b, load.flange_a);
  // the gear's support is the housing, tied to ground through the elastic bearing
  connect(idealGear.support, housing.flange_b);
  connect(housing.flange_a, multiSensor.flange_b);
  connect(multiSensor.flange_a, springDamper.flange_b);
  connect(springDamper.flange_a, fixed.flange);
  connect(fixed.flange, torque.support);
  annotation(experiment(StopTime=10, Interval=0.01),
    Documentation(info="<html><p>The reaction torque of the gear acts on its housing, an inertia held
by a stiff spring-damper to ground, so the housing oscillates slightly while the ramped motor
torque accelerates the load.</p></html>"));
end ElasticBearing;
