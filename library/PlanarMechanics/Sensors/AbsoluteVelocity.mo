within PlanarMechanics.Sensors;
model AbsoluteVelocity "Absolute velocity and angular velocity of the origin of frame_a"
  parameter Modelica.Mechanics.MultiBody.Types.ResolveInFrameA resolveInFrame =
    Modelica.Mechanics.MultiBody.Types.ResolveInFrameA.frame_a
    "Frame in which the output v is resolved (1: world, 2: frame_a, 3: frame_resolve)";
  Interfaces.Frame_a frame_a "Frame whose velocity is measured";
  Interfaces.Frame_resolve frame_resolve(fx=0, fy=0, t=0, phi=phi_resolve)
    if resolveInFrame == Modelica.Mechanics.MultiBody.Types.ResolveInFrameA.frame_resolve
    "Frame in which v is resolved, if resolveInFrame = frame_resolve";
  Modelica.Blocks.Interfaces.RealOutput v[3](
    final quantity={"Velocity", "Velocity", "AngularVelocity"}, final unit={"m/s", "m/s", "rad/s"})
    "Velocity of frame_a and its angular velocity, resolved in the frame given by resolveInFrame";
protected
  SI.Angle phi_resolve "Rotation angle of the frame in which v is resolved";
  SI.Velocity v0[2] "Velocity of frame_a, resolved in the world frame";
equation
  if resolveInFrame == Modelica.Mechanics.MultiBody.Types.ResolveInFrameA.world then
    phi_resolve = 0;
  elseif resolveInFrame == Modelica.Mechanics.MultiBody.Types.ResolveInFrameA.frame_a then
    phi_resolve = frame_a.phi;
  end if;
  // an ideal sensor takes no force
  frame_a.fx = 0;
  frame_a.fy = 0;
  frame_a.t = 0;
  // the velocity is the derivative of the world position, then turned into the resolving frame
  v0 = {der(frame_a.x), der(frame_a.y)};
  v[1] = cos(phi_resolve)*v0[1] + sin(phi_resolve)*v0[2];
  v[2] = -sin(phi_resolve)*v0[1] + cos(phi_resolve)*v0[2];
  // the angular velocity of a planar frame is the same in every frame
  v[3] = der(frame_a.phi);
end AbsoluteVelocity;
