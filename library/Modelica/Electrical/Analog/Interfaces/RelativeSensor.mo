within Modelica.Electrical.Analog.Interfaces;
partial model RelativeSensor "Sensor of a quantity between two pins, given as a Real output"
  extends Modelica.Icons.RoundSensor;
  PositivePin p "Positive pin";
  NegativePin n "Negative pin";
  Modelica.Blocks.Interfaces.RealOutput y "Measured quantity";
end RelativeSensor;
