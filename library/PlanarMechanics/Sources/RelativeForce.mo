within PlanarMechanics.Sources;
model RelativeForce "Force and torque acting between two frames (on frame_b, with the reaction on frame_a)"
  extends PlanarMechanics.Interfaces.PartialTwoFrames;
  parameter Modelica.Mechanics.MultiBody.Types.ResolveInFrameAB resolveInFrame =
    Modelica.Mechanics.MultiBody.Types.ResolveInFrameAB.frame_a
    "Frame in which the input force is resolved (1: world, 2: frame_a, 3: frame_b, 4: frame_resolve)";
  Modelica.Blocks.Interfaces.RealInput force[3]
    "x-, y-coordinates of the force on frame_b (resolved in the frame given by resolveInFrame) and the torque on frame_b";
  Interfaces.Frame_resolve frame_resolve(fx=0, fy=0, t=0, phi=phi)
    if resolveInFrame == Modelica.Mechanics.MultiBody.Types.ResolveInFrameAB.frame_resolve
    "Frame in which the force is resolved, if resolveInFrame = frame_resolve";
  SI.Angle phi "Rotation angle of the frame in which the force is resolved";
protected
  SI.Position r_ab[2] "Vector from frame_a to frame_b, resolved in the world frame";
equation
  if resolveInFrame == Modelica.Mechanics.MultiBody.Types.ResolveInFrameAB.frame_a then
    phi = frame_a.phi;
  elseif resolveInFrame == Modelica.Mechanics.MultiBody.Types.ResolveInFrameAB.frame_b then
    phi = frame_b.phi;
  elseif resolveInFrame == Modelica.Mechanics.MultiBody.Types.ResolveInFrameAB.world then
    phi = 0;
  end if;
  r_ab = {frame_b.x - frame_a.x, frame_b.y - frame_a.y};
  // the force and torque act on frame_b: its cut force is their opposite, turned into the
  // world frame
  frame_b.fx = -(cos(phi)*force[1] - sin(phi)*force[2]);
  frame_b.fy = -(sin(phi)*force[1] + cos(phi)*force[2]);
  frame_b.t = -force[3];
  // a massless element: the reaction on frame_a balances the force, and the torques balance
  // about frame_a (the force at frame_b acts with the lever r_ab)
  frame_a.fx + frame_b.fx = 0;
  frame_a.fy + frame_b.fy = 0;
  frame_a.t + frame_b.t + r_ab[1]*frame_b.fy - r_ab[2]*frame_b.fx = 0;
  annotation(Documentation(info="<html><p>The reaction on frame_a includes the moment of the
force pair about frame_a (r_ab &times; f), so that the element is free of torque as a whole.</p></html>"));
end RelativeForce;
