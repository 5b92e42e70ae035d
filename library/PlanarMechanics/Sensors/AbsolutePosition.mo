within PlanarMechanics.Sensors;
model AbsolutePosition "Absolute position and angle of the origin of frame_a"
  parameter Modelica.Mechanics.MultiBody.Types.ResolveInFrameA resolveInFrame =
    Modelica.Mechanics.MultiBody.Types.ResolveInFrameA.frame_a
    "Frame in which the output r is resolved (1: world, 2: frame_a, 3: frame_resolve)";
  Interfaces.Frame_a frame_a "Frame whose position is measured";
  Interfaces.Frame_resolve frame_resolve(fx=0, fy=0, t=0, phi=phi_resolve)
    if resolveInFrame == Modelica.Mechanics.MultiBody.Types.ResolveInFrameA.frame_resolve
    "Frame in which r is resolved, if resolveInFrame = frame_resolve";
  Modelica.Blocks.Interfaces.RealOutput r[3](
    final quantity={"Position", "Position", "Angle"}, final unit={"m", "m", "rad"})
    "Position x, y of frame_a and its angle, resolved in the frame given by resolveInFrame";
protected
  SI.Angle phi_resolve "Rotation angle of the frame in which r is resolved";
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
  // the world position turned into the resolving frame; the angle relative to that frame
  r[1] = cos(phi_resolve)*frame_a.x + sin(phi_resolve)*frame_a.y;
  r[2] = -sin(phi_resolve)*frame_a.x + cos(phi_resolve)*frame_a.y;
  r[3] = frame_a.phi - phi_resolve;
end AbsolutePosition;
