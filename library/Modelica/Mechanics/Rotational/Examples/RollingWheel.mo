within Modelica.Mechanics.Rotational.Examples;
model RollingWheel "Torque step drives a wheel and a vehicle mass against a quadratic driving resistance"
  extends Modelica.Icons.Example;
  Modelica.Mechanics.Rotational.Components.IdealRollingWheel idealRollingWheel(radius=1)
    "Wheel of radius 1 m turning rotation into translation";
  Modelica.Mechanics.Rotational.Components.Inertia inertia(J=1, phi(fixed=true, start=0),
    w(fixed=true, start=0)) "Inertia of the wheel, at rest at t = 0";
  Modelica.Mechanics.Rotational.Sources.TorqueStep torqueStep(stepTorque=10, offsetTorque=0,
    startTime=0.1, useSupport=false) "Driving torque, 10 N.m from t = 0.1 s";
  Modelica.Mechanics.Translational.Components.Mass mass(L=0, m=1) "Mass of the vehicle";
  Modelica.Mechanics.Translational.Sources.QuadraticSpeedDependentForce quadraticSpeedDependentForce(
    f_nominal=-10, ForceDirection=false, v_nominal=5)
    "Driving resistance, 10 N at 5 m/s, against the motion";
equation
  connect(torqueStep.flange, inertia.flange_a);
  connect(inertia.flange_b, idealRollingWheel.flangeR);
  connect(idealRollingWheel.flangeT, mass.flange_a);
  connect(quadraticSpeedDependentForce.flange, mass.flange_b);
  annotation(experiment(StopTime=5.0, Interval=0.001),
    Documentation(info="<html><p>The torque step accelerates the wheel's inertia and the vehicle mass
together, (J/r^2 + m)*der(v) = tau/r - 10*(v/5)^2; the speed approaches the equilibrium 5 m/s
where the driving force 10 N equals the resistance.</p></html>"));
end RollingWheel;
