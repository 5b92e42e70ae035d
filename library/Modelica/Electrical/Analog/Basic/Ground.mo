within Modelica.Electrical.Analog.Basic;
model Ground "Ground node: the reference of all potentials"
  Interfaces.Pin p "Grounded pin";
equation
  // the ground defines zero potential
  p.v = 0;
end Ground;
