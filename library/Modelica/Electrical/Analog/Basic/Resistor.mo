within Modelica.Electrical.Analog.Basic;
model Resistor "Linear resistor whose resistance may depend linearly on temperature"
  parameter SI.Resistance R(start=1) "Resistance at temperature T_ref";
  parameter SI.Temperature T_ref = 300.15 "Reference temperature of R";
  parameter SI.LinearTemperatureCoefficient alpha = 0
    "Temperature coefficient: R_actual = R*(1 + alpha*(T_heatPort - T_ref))";
  extends Modelica.Electrical.Analog.Interfaces.OnePort;
  extends Modelica.Electrical.Analog.Interfaces.ConditionalHeatPort(T=T_ref);
  SI.Resistance R_actual "Resistance at the actual temperature";
equation
  assert(1 + alpha*(T_heatPort - T_ref) >= Modelica.Constants.eps,
    "Resistor: the temperature makes the resistance zero or negative");
  // linear temperature dependence of the resistance
  R_actual = R*(1 + alpha*(T_heatPort - T_ref));
  // Ohm's law
  v = R_actual*i;
  // Joule heating
  LossPower = v*i;
end Resistor;
