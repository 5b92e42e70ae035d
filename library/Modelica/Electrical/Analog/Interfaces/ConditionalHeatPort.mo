within Modelica.Electrical.Analog.Interfaces;
partial model ConditionalHeatPort
  "Optional heat port that takes the electrical losses; fixed temperature T when it is not used"
  parameter Boolean useHeatPort = false "If true, the heat port exists and sets the temperature"
    annotation(Evaluate=true, HideResult=true);
  parameter SI.Temperature T = 293.15 "Temperature of the component when useHeatPort = false";
  // The port's temperature is the component's temperature, and the losses leave through it
  // (a flow into the component is positive, hence the minus sign).
  Modelica.Thermal.HeatTransfer.Interfaces.HeatPort_a heatPort(final T=T_heatPort, final Q_flow=-LossPower)
    if useHeatPort "Optional thermal port receiving the losses";
  SI.Power LossPower "Electrical power turned into heat (> 0 when dissipating)";
  SI.Temperature T_heatPort "Temperature of the component (heatPort.T, or T without a port)";
equation
  if not useHeatPort then
    // without a port the component stays at the fixed temperature
    T_heatPort = T;
  end if;
end ConditionalHeatPort;
