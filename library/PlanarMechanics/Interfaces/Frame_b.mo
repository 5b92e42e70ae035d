within PlanarMechanics.Interfaces;
connector Frame_b "Coordinate system fixed to the component with one cut force and cut torque (open icon)"
  extends Frame;
end Frame_b;
