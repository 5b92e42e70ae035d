within Modelica.Thermal.HeatTransfer.Interfaces;
partial model PartialElementaryConditionalHeatPort
  "Optional heat port taking the dissipated power; fixed temperature T when the port is not used"
  parameter Boolean useHeatPort = false "If true, the heat port exists" annotation(Evaluate=true, HideResult=true);
  parameter SI.Temperature T = 293.15 "Temperature of the component when useHeatPort = false";
  HeatPort_a heatPort(final T=TheatPort, final Q_flow=-lossPower) if useHeatPort
    "Optional port receiving the losses";
  SI.Power lossPower "Dissipated power leaving the component (> 0)";
  SI.Temperature TheatPort "Temperature of the component (= heatPort.T or T)";
equation
  if not useHeatPort then
    TheatPort = T;
  end if;
end PartialElementaryConditionalHeatPort;
