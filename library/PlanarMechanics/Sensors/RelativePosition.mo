within PlanarMechanics.Sensors;
model RelativePosition "Position and angle of frame_b relative to frame_a"
  parameter Modelica.Mechanics.MultiBody.Types.ResolveInFrameAB resolveInFrame =
    Modelica.Mechanics.MultiBody.Types.ResolveInFrameAB.frame_a
    "Frame in which the output r_rel is resolved (1: world, 2: frame_a, 3: frame_b, 4: frame_resolve)";
  Interfaces.Frame_a frame_a "Frame the position is measured from";
  Interfaces.Frame_b frame_b "Frame whose position is measured";
  Interfaces.Frame_resolve frame_resolve(fx=0, fy=0, t=0, phi=phi_resolve)
    if resolveInFrame == Modelica.Mechanics.MultiBody.Types.ResolveInFrameAB.frame_resolve
    "Frame in which r_rel is resolved, if resolveInFrame = frame_resolve";
  Modelica.Blocks.Interfaces.RealOutput r_rel[3](
    final quantity={"Position", "Position", "Angle"}, final unit={"m", "m", "rad"})
    "Vector from frame_a to frame_b and the angle of frame_b relative to frame_a, resolved in the frame given by resolveInFrame";
protected
  SI.Angle phi_resolve "Rotation angle of the frame in which r_rel is resolved";
equation
  if resolveInFrame == Modelica.Mechanics.MultiBody.Types.ResolveInFrameAB.world then
    phi_resolve = 0;
  elseif resolveInFrame == Modelica.Mechanics.MultiBody.Types.ResolveInFrameAB.frame_a then
    phi_resolve = frame_a.phi;
  elseif resolveInFrame == Modelica.Mechanics.MultiBody.Types.ResolveInFrameAB.frame_b then
    phi_resolve = frame_b.phi;
  end if;
  // an ideal sensor takes no force
  frame_a.fx = 0;
  frame_a.fy = 0;
  frame_a.t = 0;
  frame_b.fx = 0;
  frame_b.fy = 0;
  frame_b.t = 0;
  // the world vector from frame_a to frame_b, turned into the resolving frame
  r_rel[1] = cos(phi_resolve)*(frame_b.x - frame_a.x) + sin(phi_resolve)*(frame_b.y - frame_a.y);
  r_rel[2] = -sin(phi_resolve)*(frame_b.x - frame_a.x) + cos(phi_resolve)*(frame_b.y - frame_a.y);
  r_rel[3] = frame_b.phi - frame_a.phi;
end RelativePosition;
