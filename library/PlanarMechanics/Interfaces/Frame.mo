within PlanarMechanics.Interfaces;
connector Frame "Coordinate system in the plane: position and angle, with the cut force and cut torque"
  SI.Position x "x coordinate of the origin, resolved in the world frame";
  SI.Position y "y coordinate of the origin, resolved in the world frame";
  SI.Angle phi "Rotation angle of the frame about the z axis, relative to the world frame";
  flow SI.Force fx "Cut force in x direction, resolved in the world frame";
  flow SI.Force fy "Cut force in y direction, resolved in the world frame";
  flow SI.Torque t "Cut torque about the z axis";
end Frame;
