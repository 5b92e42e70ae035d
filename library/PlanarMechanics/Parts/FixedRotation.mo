within PlanarMechanics.Parts;
model FixedRotation "Fixed rotation of frame_b relative to frame_a by the angle alpha"
  extends PlanarMechanics.Interfaces.PartialTwoFrames;
  parameter SI.Angle alpha = 0 "Fixed rotation angle of frame_b relative to frame_a";
  parameter Boolean animate = true "= true, if animation shall be enabled (no animation in pymodelica_lite)";
equation
  // same origin, angle turned by alpha
  frame_a.x = frame_b.x;
  frame_a.y = frame_b.y;
  frame_a.phi + alpha = frame_b.phi;
  // massless: the cut forces and torques balance
  frame_a.fx + frame_b.fx = 0;
  frame_a.fy + frame_b.fy = 0;
  frame_a.t + frame_b.t = 0;
end FixedRotation;
