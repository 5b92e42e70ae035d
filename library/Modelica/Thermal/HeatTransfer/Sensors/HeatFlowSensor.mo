within Modelica.Thermal.HeatTransfer.Sensors;
model HeatFlowSensor "Heat flow rate from port_a to port_b as output signal (ideal, no temperature drop)"
  Modelica.Blocks.Interfaces.RealOutput Q_flow(unit="W") "Heat flow rate from port_a to port_b";
  Modelica.Thermal.HeatTransfer.Interfaces.HeatPort_a port_a "Inlet port";
  Modelica.Thermal.HeatTransfer.Interfaces.HeatPort_b port_b "Outlet port";
equation
  port_a.T = port_b.T;
  port_a.Q_flow + port_b.Q_flow = 0;
  Q_flow = port_a.Q_flow;
end HeatFlowSensor;
