within PlanarMechanics.Examples;
model RigidlyJoinedBodies "Several bodies fixed to one hull body: they move as one rigid body"
  extends Modelica.Icons.Example;
  inner PlanarMechanics.PlanarWorld planarWorld "Gravity g = {0, -9.81}";
  PlanarMechanics.Parts.Body hull(
    m=10, I=2,
    r(each fixed=true, start={0, 0}),
    v(each fixed=true, start={1, 0}),
    phi(fixed=true, start=0),
    w(fixed=true, start=0.5)) "The shared body the parts are fixed to";
  PlanarMechanics.Parts.FixedTranslation toMotor(r={1, 0.2}) "Hull to the motor";
  PlanarMechanics.Parts.Body motor(m=3, I=0.05) "Motor";
  PlanarMechanics.Parts.FixedTranslation toBattery(r={-0.4, -0.3}) "Hull to the battery";
  PlanarMechanics.Parts.Body battery(m=5, I=0.1) "Battery";
  PlanarMechanics.Parts.FixedTranslation toPanel(r={0, 0.6}) "Hull to the solar panel";
  PlanarMechanics.Parts.Body panel(m=2, I=0.3) "Solar panel";
  PlanarMechanics.Sources.WorldForce thrust(
    resolveInFrame=Modelica.Mechanics.MultiBody.Types.ResolveInFrameB.world)
    "Force and torque on the hull, resolved in the world frame";
  Modelica.Blocks.Sources.Constant fx(k=20) "Force along x";
  Modelica.Blocks.Sources.Constant fy(k=150) "Force along y";
  Modelica.Blocks.Sources.Constant tz(k=3) "Torque about z";
equation
  connect(hull.frame_a, toMotor.frame_a);
  connect(toMotor.frame_b, motor.frame_a);
  connect(hull.frame_a, toBattery.frame_a);
  connect(toBattery.frame_b, battery.frame_a);
  connect(hull.frame_a, toPanel.frame_a);
  connect(toPanel.frame_b, panel.frame_a);
  connect(thrust.frame_b, hull.frame_a);
  connect(fx.y, thrust.force[1]);
  connect(fy.y, thrust.force[2]);
  connect(tz.y, thrust.force[3]);
  annotation(experiment(StopTime=2, Interval=0.01),
    Documentation(info="<html><p>Each part carries its own Body and is fixed to the hull by
a FixedTranslation, as the components of a boat are. The four bodies move as one rigid body
of mass 20 kg whose centre of mass accelerates with (F + M g)/M; the index reduction removes
the constraints between them.</p></html>"));
end RigidlyJoinedBodies;
