within PlanarMechanics.Examples;
model SlidingBody "A body on an inclined prismatic joint, pushed by a force through the joint's flange"
  extends Modelica.Icons.Example;
  inner PlanarMechanics.PlanarWorld planarWorld "Gravity g = {0, -9.81}";
  PlanarMechanics.Parts.Fixed fixed(phi=0.3) "Ground, turned by 0.3 rad";
  PlanarMechanics.Joints.Prismatic prismatic(
    r={1, 0}, useFlange=true, s(fixed=true, start=0), v(fixed=true, start=1))
    "Guide along the x axis of the turned ground frame (inclined by 0.3 rad)";
  PlanarMechanics.Parts.Body body(m=2, I=0.1) "Sliding body";
  Modelica.Mechanics.Translational.Sources.Force force(useSupport=true) "Drive force along the guide, reacting on the guide";
  Modelica.Blocks.Sources.Constant push(k=15) "Drive force signal";
equation
  connect(fixed.frame, prismatic.frame_a);
  connect(prismatic.frame_b, body.frame_a);
  connect(push.y, force.f);
  connect(force.flange, prismatic.flange_a);
  connect(force.support, prismatic.support);
  annotation(experiment(StopTime=2, Interval=0.01),
    Documentation(info="<html><p>Along the guide the body feels the drive force and the
component of gravity along it: m a = f - m g sin(0.3), so s(t) = v0 t + a t<sup>2</sup>/2.</p></html>"));
end SlidingBody;
