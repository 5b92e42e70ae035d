within Modelica.Electrical.Analog.Ideal;
model Short "Short circuit: no voltage across it"
  extends Modelica.Electrical.Analog.Interfaces.OnePort;
equation
  // both pins at the same potential
  v = 0;
end Short;
