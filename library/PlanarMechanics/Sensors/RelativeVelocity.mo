within PlanarMechanics.Sensors;
model RelativeVelocity "Velocity and angular velocity of frame_b relative to frame_a"
  parameter Modelica.Mechanics.MultiBody.Types.ResolveInFrameAB resolveInFrame =
    Modelica.Mechanics.MultiBody.Types.ResolveInFrameAB.frame_a
    "Frame in which the output v_rel is resolved (1: world, 2: frame_a, 3: frame_b, 4: frame_resolve)";
  Interfaces.Frame_a frame_a "Frame the velocity is measured from";
  Interfaces.Frame_b frame_b "Frame whose velocity is measured";
  Interfaces.Frame_resolve frame_resolve(fx=0, fy=0, t=0, phi=phi_resolve)
    if resolveInFrame == Modelica.Mechanics.MultiBody.Types.ResolveInFrameAB.frame_resolve
    "Frame in which v_rel is resolved, if resolveInFrame = frame_resolve";
  Modelica.Blocks.Interfaces.RealOutput v_rel[3](
    final quantity={"Velocity", "Velocity", "AngularVelocity"}, final unit={"m/s", "m/s", "rad/s"})
    "Velocity of frame_b seen from frame_a (the derivative of the vector from frame_a to frame_b in frame_a) and the relative angular velocity, resolved in the frame given by resolveInFrame";
protected
  SI.Angle phi_resolve "Rotation angle of the frame in which v_rel is resolved";
  SI.Position r_a[2] "Vector from frame_a to frame_b, resolved in frame_a";
  SI.Velocity v_a[2] "Time derivative of r_a: the velocity seen by an observer fixed in frame_a";
  SI.Angle dphi "Angle from the resolving frame to frame_a";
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
  // the vector between the frames seen in frame_a, differentiated there (so that a point
  // fixed in frame_a has v_rel = 0), then turned from frame_a into the resolving frame
  r_a[1] = cos(frame_a.phi)*(frame_b.x - frame_a.x) + sin(frame_a.phi)*(frame_b.y - frame_a.y);
  r_a[2] = -sin(frame_a.phi)*(frame_b.x - frame_a.x) + cos(frame_a.phi)*(frame_b.y - frame_a.y);
  v_a = der(r_a);
  dphi = frame_a.phi - phi_resolve;
  v_rel[1] = cos(dphi)*v_a[1] - sin(dphi)*v_a[2];
  v_rel[2] = sin(dphi)*v_a[1] + cos(dphi)*v_a[2];
  v_rel[3] = der(frame_b.phi) - der(frame_a.phi);
end RelativeVelocity;
