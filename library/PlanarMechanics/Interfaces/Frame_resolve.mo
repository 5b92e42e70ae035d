within PlanarMechanics.Interfaces;
connector Frame_resolve "Coordinate system in which a vector is resolved (transmits no force)"
  extends Frame;
end Frame_resolve;
