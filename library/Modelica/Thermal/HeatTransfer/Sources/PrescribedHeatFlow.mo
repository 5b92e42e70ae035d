within Modelica.Thermal.HeatTransfer.Sources;
model PrescribedHeatFlow "Heat flow into the connected component given by an input signal, optionally linear in temperature"
  parameter SI.Temperature T_ref = 293.15 "Reference temperature";
  parameter SI.LinearTemperatureCoefficient alpha = 0 "Relative change of the heat flow per kelvin";
  Modelica.Blocks.Interfaces.RealInput Q_flow(unit="W") "Heat flow rate at T = T_ref";
  Modelica.Thermal.HeatTransfer.Interfaces.HeatPort_b port "Port delivering the heat";
equation
  port.Q_flow = -Q_flow*(1 + alpha*(port.T - T_ref));
end PrescribedHeatFlow;
