within PlanarMechanics.Parts;
model FixedTranslation "Massless rigid rod: a fixed translation between two frames"
  extends PlanarMechanics.Interfaces.PartialTwoFrames;
  parameter SI.Length r[2] = {1, 0}
    "Vector from frame_a to frame_b, resolved in frame_a";
  final parameter SI.Length l = sqrt(r*r) "Length of the rod";
  parameter Boolean animate = true "= true, if animation shall be enabled (pml animate draws the component)";
  parameter SI.Length zPosition = planarWorld.defaultZPosition "z position of the rod (animation)";
  SI.Position r0[2] "Vector from frame_a to frame_b, resolved in the world frame";
  Real R[2, 2] "Rotation matrix from frame_a to the world frame";
equation
  // the rod turns with frame_a
  R = {{cos(frame_a.phi), -sin(frame_a.phi)}, {sin(frame_a.phi), cos(frame_a.phi)}};
  r0 = R*r;
  // rigid connection of the positions and the angles
  frame_a.x + r0[1] = frame_b.x;
  frame_a.y + r0[2] = frame_b.y;
  frame_a.phi = frame_b.phi;
  // a massless rod: the cut forces balance, and so do the torques about frame_a
  // (the force at frame_b acts with the lever r0)
  frame_a.fx + frame_b.fx = 0;
  frame_a.fy + frame_b.fy = 0;
  frame_a.t + frame_b.t + r0[1]*frame_b.fy - r0[2]*frame_b.fx = 0;
  annotation(__pml_shape(x = frame_a.x, y = frame_a.y, phi = frame_a.phi, visible = animate,
    graphics = {Line(points = {{0, 0}, {r[1], r[2]}}, color = {100, 100, 100}, thickness = 3)}));
end FixedTranslation;
