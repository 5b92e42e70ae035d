within PlanarMechanics.Joints;
model Prismatic "Prismatic joint: frame_b translates along the direction r fixed in frame_a"
  extends PlanarMechanics.Interfaces.PartialTwoFrames;
  parameter Boolean useFlange = false
    "= true, if the 1-dim. translational flange and support are enabled, otherwise the joint force is 0"
    annotation(Evaluate=true, HideResult=true);
  parameter Boolean animate = true "= true, if animation shall be enabled (pml animate draws the component)";
  parameter StateSelect stateSelect = StateSelect.default
    "Priority to use s and v as states" annotation(HideResult=true);
  parameter SI.Position r[2](start={1, 0})
    "Direction of the joint axis, resolved in frame_a (its length does not matter)";
  final parameter SI.Length l = sqrt(r*r) "Length of r";
  final parameter Real e[2](each final unit="1") = r/l "Unit vector along the joint axis, resolved in frame_a";
  Modelica.Mechanics.Translational.Interfaces.Flange_a flange_a(f=f, s=s) if useFlange
    "1-dim. translational flange that drives the joint (its position is the elongation)";
  Modelica.Mechanics.Translational.Interfaces.Flange_b support(s=0) if useFlange
    "1-dim. translational flange of the drive support (fixed in frame_a)";
  SI.Position s(final stateSelect=stateSelect, start=0) "Elongation of the joint along e";
  SI.Velocity v(final stateSelect=stateSelect, start=0) "Velocity of elongation";
  SI.Acceleration a(start=0) "Acceleration of elongation";
  SI.Force f "Driving force of the joint along e, acting on frame_b";
  Real e0[2] "Unit vector along the joint axis, resolved in the world frame";
  SI.Position r0[2] "Vector from frame_a to frame_b, resolved in the world frame";
  Real R[2, 2] "Rotation matrix from frame_a to the world frame";
equation
  // the axis turns with frame_a
  R = {{cos(frame_a.phi), -sin(frame_a.phi)}, {sin(frame_a.phi), cos(frame_a.phi)}};
  e0 = R*e;
  r0 = e0*s;
  // kinematics of the joint coordinate
  v = der(s);
  a = der(v);
  // without a flange the joint slides freely
  if not useFlange then
    f = 0;
  end if;
  // frame_b is displaced by s along the axis and keeps the angle of frame_a
  frame_a.x + r0[1] = frame_b.x;
  frame_a.y + r0[2] = frame_b.y;
  frame_a.phi = frame_b.phi;
  // massless joint: forces balance, torques balance about frame_a (lever r0)
  frame_a.fx + frame_b.fx = 0;
  frame_a.fy + frame_b.fy = 0;
  frame_a.t + frame_b.t + r0[1]*frame_b.fy - r0[2]*frame_b.fx = 0;
  // the force along the axis is the drive force
  {frame_a.fx, frame_a.fy}*e0 = f;
  annotation(__pml_shape(x = frame_a.x, y = frame_a.y, phi = frame_a.phi, visible = animate,
    graphics = {Line(points = {{0, 0}, {e[1]*s, e[2]*s}}, color = {230, 150, 60}, thickness = 1.5),
      Polygon(points = {
        {e[1]*(s - planarWorld.defaultJointLength/2) - e[2]*planarWorld.defaultJointWidth/2, e[2]*(s - planarWorld.defaultJointLength/2) + e[1]*planarWorld.defaultJointWidth/2},
        {e[1]*(s + planarWorld.defaultJointLength/2) - e[2]*planarWorld.defaultJointWidth/2, e[2]*(s + planarWorld.defaultJointLength/2) + e[1]*planarWorld.defaultJointWidth/2},
        {e[1]*(s + planarWorld.defaultJointLength/2) + e[2]*planarWorld.defaultJointWidth/2, e[2]*(s + planarWorld.defaultJointLength/2) - e[1]*planarWorld.defaultJointWidth/2},
        {e[1]*(s - planarWorld.defaultJointLength/2) + e[2]*planarWorld.defaultJointWidth/2, e[2]*(s - planarWorld.defaultJointLength/2) - e[1]*planarWorld.defaultJointWidth/2}},
        fillColor = {255, 128, 0}, lineColor = {128, 64, 0})}));
end Prismatic;
