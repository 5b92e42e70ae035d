within Modelica.Thermal.HeatTransfer.Celsius;
model TemperatureSensor "Absolute temperature of a port in degree Celsius as output signal"
  Modelica.Blocks.Interfaces.RealOutput T(unit="degC") "Temperature at the port, degC";
  Modelica.Thermal.HeatTransfer.Interfaces.HeatPort_a port "Measured port (takes no heat)";
equation
  T = Modelica.Units.Conversions.to_degC(port.T);
  port.Q_flow = 0;
end TemperatureSensor;
