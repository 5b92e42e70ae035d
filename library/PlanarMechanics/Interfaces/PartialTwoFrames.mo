within PlanarMechanics.Interfaces;
partial model PartialTwoFrames "Base class of components with two frames"
  Frame_a frame_a "Coordinate system fixed to the component with one cut force and cut torque";
  Frame_b frame_b "Coordinate system fixed to the component with one cut force and cut torque";
protected
  outer PlanarMechanics.PlanarWorld planarWorld "Planar world model";
end PartialTwoFrames;
