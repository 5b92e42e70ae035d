within PlanarMechanics.Parts;
model Body "Body with mass and moment of inertia, its frame at the centre of mass"
  Interfaces.Frame_a frame_a "Frame at the centre of mass";
  outer PlanarWorld planarWorld "Planar world model";
  parameter Boolean animate = true "= true, if animation shall be enabled (pml animate draws the component)";
  parameter StateSelect stateSelect = StateSelect.default
    "Priority to use r, v, phi and w as states" annotation(HideResult=true);
  parameter SI.Mass m(min=0, start=1) "Mass of the body";
  parameter SI.Inertia I(min=0, start=0.1) "Moment of inertia about the z axis through the centre of mass";
  parameter SI.Acceleration g[2] = planarWorld.g "Local gravity acting on the mass";
  parameter SI.Length zPosition = planarWorld.defaultZPosition "z position of the body (animation)";
  SI.Force f[2] "Force on the body at frame_a, resolved in the world frame";
  SI.Position r[2](each final stateSelect=stateSelect, start={0, 0})
    "Position of the centre of mass, resolved in the world frame";
  SI.Velocity v[2](each final stateSelect=stateSelect, start={0, 0})
    "Velocity of the centre of mass, resolved in the world frame";
  SI.Acceleration a[2](start={0, 0}) "Acceleration of the centre of mass, resolved in the world frame";
  SI.Angle phi(final stateSelect=stateSelect, start=0) "Rotation angle of the body";
  SI.AngularVelocity w(final stateSelect=stateSelect, start=0) "Angular velocity of the body";
  SI.AngularAcceleration z(start=0) "Angular acceleration of the body";
equation
  // the body's frame is its centre of mass
  r = {frame_a.x, frame_a.y};
  phi = frame_a.phi;
  // kinematics: velocity and acceleration are time derivatives of the position
  v = der(r);
  a = der(v);
  w = der(phi);
  z = der(w);
  // Newton's law: the cut force at frame_a and the weight accelerate the mass
  f = {frame_a.fx, frame_a.fy};
  m*a = f + m*g;
  // Euler's law about the centre of mass (a planar body has one rotational degree of freedom)
  I*z = frame_a.t;
  annotation(__pml_shape(x = frame_a.x, y = frame_a.y, phi = frame_a.phi, visible = animate,
    graphics = {Ellipse(extent = {{-planarWorld.defaultBodyDiameter/2, -planarWorld.defaultBodyDiameter/2},
      {planarWorld.defaultBodyDiameter/2, planarWorld.defaultBodyDiameter/2}},
      fillColor = {0, 128, 255}, lineColor = {0, 64, 128}),
    Line(points = {{0, 0}, {planarWorld.defaultBodyDiameter/2, 0}}, color = "white", thickness = 1.5)}),
    Documentation(info="<html><p>A rigid body: a point mass <code>m</code> at the
origin of <code>frame_a</code> with the moment of inertia <code>I</code> about the z axis. Gravity
<code>g</code> is taken from the <code>planarWorld</code>.</p></html>"));
end Body;
