within PlanarMechanics.Examples;
model Pendulum "A body on a rod, hinged to the ground by a revolute joint"
  extends Modelica.Icons.Example;
  parameter SI.Length L = 1 "Length of the rod (from the hinge to the centre of mass)";
  parameter SI.Mass m = 1 "Mass of the body";
  parameter SI.Inertia I = 0.01 "Moment of inertia of the body about its centre of mass";
  inner PlanarMechanics.PlanarWorld planarWorld "Gravity g = {0, -9.81}";
  PlanarMechanics.Parts.Fixed fixed "Hinge point on the ground";
  PlanarMechanics.Joints.Revolute revolute(
    phi(fixed=true, start=0), w(fixed=true, start=0))
    "Hinge; phi = 0: the rod is horizontal, phi = -pi/2: it hangs down";
  PlanarMechanics.Parts.FixedTranslation rod(r={L, 0}) "Massless rod";
  PlanarMechanics.Parts.Body body(m=m, I=I) "Pendulum body";
equation
  connect(fixed.frame, revolute.frame_a);
  connect(revolute.frame_b, rod.frame_a);
  connect(rod.frame_b, body.frame_a);
  annotation(experiment(StopTime=5, Interval=0.01),
    Documentation(info="<html><p>Released from the horizontal position, the pendulum swings
through half a circle. The energy m |v|<sup>2</sup>/2 + I w<sup>2</sup>/2 + m g y is
conserved; for small swings about phi = -pi/2 the period is
2 pi sqrt((I + m L<sup>2</sup>)/(m g L)).</p></html>"));
end Pendulum;
