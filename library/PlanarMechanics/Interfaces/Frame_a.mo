within PlanarMechanics.Interfaces;
connector Frame_a "Coordinate system fixed to the component with one cut force and cut torque (filled icon)"
  extends Frame;
end Frame_a;
