within PlanarMechanics.Parts;
model Fixed "Frame fixed in the world frame at a given position and orientation"
  parameter SI.Position r[2] = {0, 0} "Fixed x, y position, resolved in the world frame";
  parameter SI.Angle phi = 0 "Fixed rotation angle";
  parameter Boolean animate = true "= true, if animation shall be enabled (pml animate draws the component)";
  Interfaces.Frame_b frame "Frame fixed in the world";
equation
  // the frame does not move; the cut force and torque are the reaction of the ground
  {frame.x, frame.y} = r;
  frame.phi = phi;
  annotation(__pml_shape(x = frame.x, y = frame.y, phi = frame.phi, visible = animate,
    graphics = {Line(points = {{-0.08, 0}, {0.08, 0}}, color = "black", thickness = 2),
      {Line(points = {{-0.08 + 0.04*(k - 1), 0}, {-0.11 + 0.04*(k - 1), -0.03}}, color = "black") for k in 1:5}}));
end Fixed;
