within PlanarMechanics.Sources;
model WorldForce "External force and torque acting at frame_b, given by 3 signals and resolved in the world frame or in frame_b"
  outer PlanarWorld planarWorld "Planar world model";
  parameter Modelica.Mechanics.MultiBody.Types.ResolveInFrameB resolveInFrame =
    Modelica.Mechanics.MultiBody.Types.ResolveInFrameB.frame_b
    "Frame in which the input force is resolved (1: world, 2: frame_b, 3: frame_resolve)";
  parameter Boolean animation = true "= true, if animation shall be enabled (no animation in pymodelica_lite)";
  parameter Real N_to_m(unit="N/m") = planarWorld.defaultN_to_m
    "Force arrow scaling (length = force/N_to_m)";
  parameter Real Nm_to_m(unit="N.m/m") = planarWorld.defaultNm_to_m
    "Torque arrow scaling (length = torque/Nm_to_m)";
  Interfaces.Frame_b frame_b "Frame on which the force and torque act";
  Modelica.Blocks.Interfaces.RealInput force[3]
    "x-, y-coordinates of the force (resolved in the frame given by resolveInFrame) and the torque";
  Interfaces.Frame_resolve frame_resolve(fx=0, fy=0, t=0, phi=phi)
    if resolveInFrame == Modelica.Mechanics.MultiBody.Types.ResolveInFrameB.frame_resolve
    "Frame in which the force is resolved, if resolveInFrame = frame_resolve";
  SI.Angle phi "Rotation angle of the frame in which the force is resolved";
equation
  if resolveInFrame == Modelica.Mechanics.MultiBody.Types.ResolveInFrameB.frame_b then
    phi = frame_b.phi;
  elseif resolveInFrame == Modelica.Mechanics.MultiBody.Types.ResolveInFrameB.world then
    phi = 0;
  end if;
  // the force acts on the frame the source is attached to: the cut force at frame_b is its
  // opposite, turned from the resolving frame into the world frame
  frame_b.fx = -(cos(phi)*force[1] - sin(phi)*force[2]);
  frame_b.fy = -(sin(phi)*force[1] + cos(phi)*force[2]);
  frame_b.t = -force[3];
end WorldForce;
