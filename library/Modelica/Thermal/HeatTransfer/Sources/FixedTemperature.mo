within Modelica.Thermal.HeatTransfer.Sources;
model FixedTemperature "Port held at a constant temperature (in kelvin)"
  parameter SI.Temperature T "Temperature at the port";
  Modelica.Thermal.HeatTransfer.Interfaces.HeatPort_b port "Port at temperature T";
equation
  port.T = T;
end FixedTemperature;
