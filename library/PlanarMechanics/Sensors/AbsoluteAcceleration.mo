within PlanarMechanics.Sensors;
model AbsoluteAcceleration "Absolute acceleration and angular acceleration of the origin of frame_a"
  parameter Modelica.Mechanics.MultiBody.Types.ResolveInFrameA resolveInFrame =
    Modelica.Mechanics.MultiBody.Types.ResolveInFrameA.frame_a
    "Frame in which the output a is resolved (1: world, 2: frame_a, 3: frame_resolve)";
  Interfaces.Frame_a frame_a "Frame whose acceleration is measured";
  Interfaces.Frame_resolve frame_resolve(fx=0, fy=0, t=0, phi=phi_resolve)
    if resolveInFrame == Modelica.Mechanics.MultiBody.Types.ResolveInFrameA.frame_resolve
    "Frame in which a is resolved, if resolveInFrame = frame_resolve";
  Modelica.Blocks.Interfaces.RealOutput a[3](
    final quantity={"Acceleration", "Acceleration", "AngularAcceleration"},
    final unit={"m/s2", "m/s2", "rad/s2"})
    "Acceleration of frame_a and its angular acceleration, resolved in the frame given by resolveInFrame";
protected
  SI.Angle phi_resolve "Rotation angle of the frame in which a is resolved";
  SI.Velocity v0[2] "Velocity of frame_a, resolved in the world frame";
  SI.AngularVelocity w0 "Angular velocity of frame_a";
  SI.Acceleration a0[2] "Acceleration of frame_a, resolved in the world frame";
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
  // second derivatives of the world position and of the angle
  v0 = {der(frame_a.x), der(frame_a.y)};
  a0 = der(v0);
  w0 = der(frame_a.phi);
  // the world acceleration turned into the resolving frame
  a[1] = cos(phi_resolve)*a0[1] + sin(phi_resolve)*a0[2];
  a[2] = -sin(phi_resolve)*a0[1] + cos(phi_resolve)*a0[2];
  a[3] = der(w0);
end AbsoluteAcceleration;
