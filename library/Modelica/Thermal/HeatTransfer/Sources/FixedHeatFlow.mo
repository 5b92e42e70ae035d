within Modelica.Thermal.HeatTransfer.Sources;
model FixedHeatFlow "Constant heat flow into the connected component, optionally linear in temperature"
  parameter SI.HeatFlowRate Q_flow "Heat flow rate at T = T_ref";
  parameter SI.Temperature T_ref = 293.15 "Reference temperature";
  parameter SI.LinearTemperatureCoefficient alpha = 0 "Relative change of the heat flow per kelvin";
  Modelica.Thermal.HeatTransfer.Interfaces.HeatPort_b port "Port delivering the heat";
equation
  port.Q_flow = -Q_flow*(1 + alpha*(port.T - T_ref));
end FixedHeatFlow;
