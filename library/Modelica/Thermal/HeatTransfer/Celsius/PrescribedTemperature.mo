within Modelica.Thermal.HeatTransfer.Celsius;
model PrescribedTemperature "Port held at the temperature in degree Celsius given by an input signal"
  Modelica.Thermal.HeatTransfer.Interfaces.HeatPort_b port "Port at temperature T";
  Modelica.Blocks.Interfaces.RealInput T(unit="degC") "Temperature at the port, degC";
equation
  port.T = Modelica.Units.Conversions.from_degC(T);
end PrescribedTemperature;
