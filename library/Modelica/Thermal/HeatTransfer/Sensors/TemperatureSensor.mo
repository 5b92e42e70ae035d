within Modelica.Thermal.HeatTransfer.Sensors;
model TemperatureSensor "Absolute temperature (in kelvin) of a port as output signal"
  Modelica.Blocks.Interfaces.RealOutput T(unit="K") "Temperature at the port";
  Modelica.Thermal.HeatTransfer.Interfaces.HeatPort_a port "Measured port (takes no heat)";
equation
  T = port.T;
  port.Q_flow = 0;
end TemperatureSensor;
