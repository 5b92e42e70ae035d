within Modelica.Thermal.HeatTransfer.Sensors;
model RelTemperatureSensor "Temperature difference of two ports as output signal"
  Modelica.Thermal.HeatTransfer.Interfaces.HeatPort_a port_a "First port";
  Modelica.Thermal.HeatTransfer.Interfaces.HeatPort_b port_b "Second port";
  Modelica.Blocks.Interfaces.RealOutput T_rel(unit="K") "port_a.T - port_b.T";
equation
  T_rel = port_a.T - port_b.T;
  0 = port_a.Q_flow;
  0 = port_b.Q_flow;
end RelTemperatureSensor;
