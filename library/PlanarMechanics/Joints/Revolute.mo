within PlanarMechanics.Joints;
model Revolute "Revolute joint: frame_b turns about the z axis through frame_a"
  extends PlanarMechanics.Interfaces.PartialTwoFrames;
  parameter Boolean useFlange = false
    "= true, if the 1-dim. rotational flange and support are enabled, otherwise the joint torque is 0"
    annotation(Evaluate=true, HideResult=true);
  parameter Boolean animate = true "= true, if animation shall be enabled (pml animate draws the component)";
  parameter StateSelect stateSelect = StateSelect.default
    "Priority to use phi and w as states" annotation(HideResult=true);
  Modelica.Mechanics.Rotational.Interfaces.Flange_a flange_a(phi=phi, tau=t) if useFlange
    "1-dim. rotational flange that drives the joint (its angle is the joint angle)";
  Modelica.Mechanics.Rotational.Interfaces.Flange_b support(phi=0) if useFlange
    "1-dim. rotational flange of the drive support (fixed in frame_a)";
  SI.Angle phi(final stateSelect=stateSelect, start=0) "Rotation angle of frame_b relative to frame_a";
  SI.AngularVelocity w(final stateSelect=stateSelect, start=0) "Relative angular velocity";
  SI.AngularAcceleration z(start=0) "Relative angular acceleration";
  SI.Torque t "Driving torque of the joint, acting on frame_b (its reaction on frame_a)";
equation
  // kinematics of the joint coordinate
  w = der(phi);
  z = der(w);
  // without a flange the joint turns freely
  if not useFlange then
    t = 0;
  end if;
  // the two frames share their origin; frame_b is turned by phi
  frame_a.x = frame_b.x;
  frame_a.y = frame_b.y;
  frame_a.phi + phi = frame_b.phi;
  // massless joint: the forces balance, and the torque transmitted is the drive torque
  frame_a.fx + frame_b.fx = 0;
  frame_a.fy + frame_b.fy = 0;
  frame_a.t + frame_b.t = 0;
  frame_a.t = t;
  annotation(__pml_shape(x = frame_a.x, y = frame_a.y, phi = frame_b.phi, visible = animate,
    graphics = {Ellipse(extent = {{-planarWorld.defaultJointWidth/2, -planarWorld.defaultJointWidth/2},
      {planarWorld.defaultJointWidth/2, planarWorld.defaultJointWidth/2}},
      fillColor = {255, 0, 0}, lineColor = {128, 0, 0})}));
end Revolute;
