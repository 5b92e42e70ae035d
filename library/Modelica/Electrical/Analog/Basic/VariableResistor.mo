within Modelica.Electrical.Analog.Basic;
model VariableResistor "Linear resistor with the resistance (at T_ref) given by an input signal"
  parameter SI.Temperature T_ref = 300.15 "Reference temperature of the resistance input";
  parameter SI.LinearTemperatureCoefficient alpha = 0
    "Temperature coefficient: R_actual = R*(1 + alpha*(T_heatPort - T_ref))";
  extends Modelica.Electrical.Analog.Interfaces.OnePort;
  extends Modelica.Electrical.Analog.Interfaces.ConditionalHeatPort(T=T_ref);
  SI.Resistance R_actual "Resistance at the actual temperature";
  Modelica.Blocks.Interfaces.RealInput R(unit="Ohm") "Resistance at T_ref";
equation
  assert(1 + alpha*(T_heatPort - T_ref) >= Modelica.Constants.eps,
    "VariableResistor: the temperature makes the resistance zero or negative");
  // linear temperature dependence of the resistance
  R_actual = R*(1 + alpha*(T_heatPort - T_ref));
  // Ohm's law
  v = R_actual*i;
  // Joule heating
  LossPower = v*i;
end VariableResistor;
