within Modelica.Mechanics.Rotational.Interfaces;
connector Flange "Rotational flange (common base of all rotational connectors)"
  SI.Angle phi "Absolute rotation angle of the flange";
  flow SI.Torque tau "Cut torque, positive when acting on the component about the axis";
end Flange;
