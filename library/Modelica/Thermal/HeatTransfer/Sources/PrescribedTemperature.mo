within Modelica.Thermal.HeatTransfer.Sources;
model PrescribedTemperature "Port held at the temperature (in kelvin) given by an input signal"
  Modelica.Thermal.HeatTransfer.Interfaces.HeatPort_b port "Port at temperature T";
  Modelica.Blocks.Interfaces.RealInput T(unit="K") "Temperature at the port";
equation
  port.T = T;
end PrescribedTemperature;
