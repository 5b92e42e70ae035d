within Modelica.Mechanics.Rotational.Interfaces;
connector Support "Rotational flange of a support or housing"
  extends Flange;
end Support;
