within Modelica.Mechanics.Translational.Interfaces;
connector Support "Translational flange of a support or housing"
  extends Flange;
end Support;
