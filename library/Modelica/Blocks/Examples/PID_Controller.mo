within Modelica.Blocks.Examples;
model PID_Controller "A drive train whose speed is controlled by a LimPID (as PI controller)"
  extends Modelica.Icons.Example;
  parameter SI.Angle driveAngle = 1.570796326794897 "Angle the drive is to turn";
  Modelica.Blocks.Continuous.LimPID PI(
    k=100,
    Ti=0.1,
    yMax=12,
    Ni=0.1,
    initType=Modelica.Blocks.Types.Init.SteadyState,
    controllerType=Modelica.Blocks.Types.SimpleController.PI,
    limiter(u(start=0))) "Speed controller, output limited to 12 N.m";
  Modelica.Mechanics.Rotational.Components.Inertia inertia1(
    phi(fixed=true, start=0),
    J=1,
    a(fixed=true, start=0)) "Motor inertia";
  Modelica.Mechanics.Rotational.Sources.Torque torque "Motor torque";
  Modelica.Mechanics.Rotational.Components.SpringDamper spring(
    c=1e4,
    d=100,
    stateSelect=StateSelect.prefer,
    w_rel(fixed=true)) "Elastic shaft";
  Modelica.Mechanics.Rotational.Components.Inertia inertia2(J=2) "Load inertia";
  Modelica.Blocks.Sources.KinematicPTP kinematicPTP(
    startTime=0.5,
    deltaq={driveAngle},
    qd_max={1},
    qdd_max={1}) "Reference acceleration of a point-to-point move";
  Modelica.Blocks.Continuous.Integrator integrator(initType=Modelica.Blocks.Types.Init.InitialState)
    "Reference speed";
  Modelica.Mechanics.Rotational.Sensors.SpeedSensor speedSensor "Measured motor speed";
  Modelica.Mechanics.Rotational.Sources.ConstantTorque loadTorque(tau_constant=10, useSupport=false)
    "Load torque of 10 N.m";
initial equation
  der(spring.w_rel) = 0;
equation
  connect(spring.flange_b, inertia2.flange_a);
  connect(inertia1.flange_b, spring.flange_a);
  connect(torque.flange, inertia1.flange_a);
  connect(kinematicPTP.y[1], integrator.u);
  connect(speedSensor.flange, inertia1.flange_b);
  connect(loadTorque.flange, inertia2.flange_b);
  connect(PI.y, torque.tau);
  connect(speedSensor.w, PI.u_m);
  connect(integrator.y, PI.u_s);
  annotation(experiment(StopTime=4));
end PID_Controller;
