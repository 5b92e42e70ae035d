within PlanarMechanics.Examples;
model DoublePendulum "Two bodies on rods, hinged to the ground and to each other"
  extends Modelica.Icons.Example;
  inner PlanarMechanics.PlanarWorld planarWorld "Gravity g = {0, -9.81}";
  PlanarMechanics.Parts.Fixed fixed "Hinge point on the ground";
  PlanarMechanics.Joints.Revolute revolute1(
    phi(fixed=true, start=0.5), w(fixed=true, start=0)) "Hinge on the ground";
  PlanarMechanics.Parts.FixedTranslation rod1(r={1, 0}) "Upper rod";
  PlanarMechanics.Parts.Body body1(m=1, I=0.1) "Upper body";
  PlanarMechanics.Joints.Revolute revolute2(
    phi(fixed=true, start=0), w(fixed=true, start=0)) "Hinge between the two rods";
  PlanarMechanics.Parts.FixedTranslation rod2(r={0.8, 0}) "Lower rod";
  PlanarMechanics.Parts.Body body2(m=0.5, I=0.05) "Lower body";
equation
  connect(fixed.frame, revolute1.frame_a);
  connect(revolute1.frame_b, rod1.frame_a);
  connect(rod1.frame_b, body1.frame_a);
  connect(rod1.frame_b, revolute2.frame_a);
  connect(revolute2.frame_b, rod2.frame_a);
  connect(rod2.frame_b, body2.frame_a);
  annotation(experiment(StopTime=3, Interval=0.01),
    Documentation(info="<html><p>A chaotic motion without friction: the sum of the kinetic
and potential energy of both bodies stays constant.</p></html>"));
end DoublePendulum;
