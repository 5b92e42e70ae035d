within Modelica.Thermal.HeatTransfer.Celsius;
model FromKelvin "Conversion block: kelvin to degree Celsius"
  Modelica.Blocks.Interfaces.RealInput Kelvin(unit="K") "Temperature in K";
  Modelica.Blocks.Interfaces.RealOutput Celsius(unit="degC") "Temperature in degC";
equation
  Celsius = Modelica.Units.Conversions.to_degC(Kelvin);
end FromKelvin;
