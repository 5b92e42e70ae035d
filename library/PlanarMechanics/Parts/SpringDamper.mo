within PlanarMechanics.Parts;
model SpringDamper "Linear spring and damper between two frames, along the world x and y axes and about z"
  extends PlanarMechanics.Interfaces.PartialTwoFrames;
  parameter StateSelect stateSelect = StateSelect.default
    "Priority to use s_relx, s_rely and phi_rel as states" annotation(HideResult=true);
  parameter SI.TranslationalSpringConstant c_x(final min=0, start=1) "Spring constant in x direction";
  parameter SI.TranslationalSpringConstant c_y(final min=0, start=1) "Spring constant in y direction";
  parameter SI.RotationalSpringConstant c_phi(final min=0, start=1.0e5) "Rotational spring constant";
  parameter SI.TranslationalDampingConstant d_x(final min=0, start=1) "Damping constant in x direction";
  parameter SI.TranslationalDampingConstant d_y(final min=0, start=1) "Damping constant in y direction";
  parameter SI.RotationalDampingConstant d_phi(final min=0, start=1) "Rotational damping constant";
  parameter SI.Position s_relx0 = 0 "Unstretched spring length in x direction";
  parameter SI.Position s_rely0 = 0 "Unstretched spring length in y direction";
  parameter SI.Angle phi_rel0 = 0 "Unstretched spring angle";
  parameter Boolean animate = true "= true, if animation shall be enabled (pml animate draws the component)";
  SI.Position s_relx(final stateSelect=stateSelect) "Distance from frame_a to frame_b along x";
  SI.Position s_rely(final stateSelect=stateSelect) "Distance from frame_a to frame_b along y";
  SI.Angle phi_rel(final stateSelect=stateSelect, start=0) "Angle of frame_b relative to frame_a";
  SI.Velocity v_relx "Relative velocity along x";
  SI.Velocity v_rely "Relative velocity along y";
  SI.AngularVelocity w_rel(start=0) "Relative angular velocity";
  SI.Force f_x "Force on frame_a along x (its opposite acts on frame_b)";
  SI.Force f_y "Force on frame_a along y (its opposite acts on frame_b)";
  SI.Torque tau "Torque on frame_a from the rotational spring and damper (its opposite acts on frame_b)";
equation
  // relative motion in the world axes
  s_relx = frame_b.x - frame_a.x;
  s_rely = frame_b.y - frame_a.y;
  phi_rel = frame_b.phi - frame_a.phi;
  v_relx = der(s_relx);
  v_rely = der(s_rely);
  w_rel = der(phi_rel);
  // Hooke and viscous laws: a stretched spring pulls the frames together
  f_x = c_x*(s_relx - s_relx0) + d_x*v_relx;
  f_y = c_y*(s_rely - s_rely0) + d_y*v_rely;
  tau = c_phi*(phi_rel - phi_rel0) + d_phi*w_rel;
  // cut forces: +f on frame_b's cut is a force -f on the body there
  frame_b.fx = f_x;
  frame_b.fy = f_y;
  frame_a.fx = -f_x;
  frame_a.fy = -f_y;
  frame_b.t = tau;
  // massless: the torques balance about frame_a, with the lever of the force at frame_b
  frame_a.t + frame_b.t + s_relx*frame_b.fy - s_rely*frame_b.fx = 0;
  annotation(__pml_shape(visible = animate,
    graphics = {Line(points = {{frame_a.x, frame_a.y}, {frame_b.x, frame_b.y}}, color = {0, 160, 0}, thickness = 1.5)}),
    Documentation(info="<html><p>The spring and damper act along the axes of the
world frame. Unlike a pure torque pair, the reaction torque on frame_a includes the moment of
the force pair (the element is massless and free of torque as a whole).</p></html>"));
end SpringDamper;
