within Modelica.Electrical.Analog.Basic;
model VariableConductor "Linear conductor with the conductance (at T_ref) given by an input signal"
  parameter SI.Temperature T_ref = 300.15 "Reference temperature of the conductance input";
  parameter SI.LinearTemperatureCoefficient alpha = 0
    "Temperature coefficient of the resistance: G_actual = G/(1 + alpha*(T_heatPort - T_ref))";
  extends Modelica.Electrical.Analog.Interfaces.OnePort;
  extends Modelica.Electrical.Analog.Interfaces.ConditionalHeatPort(T=T_ref);
  SI.Conductance G_actual "Conductance at the actual temperature";
  Modelica.Blocks.Interfaces.RealInput G(unit="S") "Conductance at T_ref";
equation
  assert(1 + alpha*(T_heatPort - T_ref) >= Modelica.Constants.eps,
    "VariableConductor: the temperature makes the conductance infinite or negative");
  // the resistance 1/G grows linearly with temperature
  G_actual = G/(1 + alpha*(T_heatPort - T_ref));
  // Ohm's law in conductance form
  i = G_actual*v;
  // Joule heating
  LossPower = v*i;
end VariableConductor;
