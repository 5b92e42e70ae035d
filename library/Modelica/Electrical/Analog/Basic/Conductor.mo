within Modelica.Electrical.Analog.Basic;
model Conductor "Linear conductor whose resistance may depend linearly on temperature"
  parameter SI.Conductance G(start=1) "Conductance at temperature T_ref";
  parameter SI.Temperature T_ref = 300.15 "Reference temperature of G";
  parameter SI.LinearTemperatureCoefficient alpha = 0
    "Temperature coefficient of the resistance: G_actual = G/(1 + alpha*(T_heatPort - T_ref))";
  extends Modelica.Electrical.Analog.Interfaces.OnePort;
  extends Modelica.Electrical.Analog.Interfaces.ConditionalHeatPort(T=T_ref);
  SI.Conductance G_actual "Conductance at the actual temperature";
equation
  assert(1 + alpha*(T_heatPort - T_ref) >= Modelica.Constants.eps,
    "Conductor: the temperature makes the conductance infinite or negative");
  // the resistance 1/G grows linearly with temperature
  G_actual = G/(1 + alpha*(T_heatPort - T_ref));
  // Ohm's law in conductance form
  i = G_actual*v;
  // Joule heating
  LossPower = v*i;
end Conductor;
