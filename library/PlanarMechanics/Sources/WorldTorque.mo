within PlanarMechanics.Sources;
model WorldTorque "External torque about the z axis acting at frame_b, given by a signal"
  parameter Boolean animation = true "= true, if animation shall be enabled (no animation in pymodelica_lite)";
  Interfaces.Frame_b frame_b "Frame on which the torque acts";
  Modelica.Blocks.Interfaces.RealInput tau(unit="N.m")
    "Torque about the z axis acting on frame_b (the same in every planar frame)";
equation
  // a pure torque: no force; the cut torque at frame_b is the opposite of the applied one
  frame_b.fx = 0;
  frame_b.fy = 0;
  frame_b.t = -tau;
end WorldTorque;
