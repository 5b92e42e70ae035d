within Modelica.Thermal.HeatTransfer.Celsius;
model FixedTemperature "Port held at a constant temperature given in degree Celsius"
  parameter Modelica.Units.NonSI.Temperature_degC T "Temperature at the port, degC";
  Modelica.Thermal.HeatTransfer.Interfaces.HeatPort_b port "Port at temperature T";
equation
  port.T = Modelica.Units.Conversions.from_degC(T);
end FixedTemperature;
