within Modelica.Thermal.HeatTransfer.Celsius;
model ToKelvin "Conversion block: degree Celsius to kelvin"
  Modelica.Blocks.Interfaces.RealInput Celsius(unit="degC") "Temperature in degC";
  Modelica.Blocks.Interfaces.RealOutput Kelvin(unit="K") "Temperature in K";
equation
  Kelvin = Modelica.Units.Conversions.from_degC(Celsius);
end ToKelvin;
