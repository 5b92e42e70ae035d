within Modelica.Thermal.HeatTransfer.Interfaces;
partial model Element1D "Element without heat storage between two ports (heat flows through it)"
  SI.HeatFlowRate Q_flow "Heat flow rate from port_a to port_b";
  SI.TemperatureDifference dT "Temperature drop port_a.T - port_b.T";
  HeatPort_a port_a "Port on side a";
  HeatPort_b port_b "Port on side b";
equation
  dT = port_a.T - port_b.T;
  port_a.Q_flow = Q_flow;
  port_b.Q_flow = -Q_flow;
end Element1D;
