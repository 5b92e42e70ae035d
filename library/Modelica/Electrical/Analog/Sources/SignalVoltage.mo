within Modelica.Electrical.Analog.Sources;
model SignalVoltage "Ideal voltage source whose voltage is an input signal"
  Modelica.Electrical.Analog.Interfaces.PositivePin p "Positive pin";
  Modelica.Electrical.Analog.Interfaces.NegativePin n "Negative pin";
  Modelica.Blocks.Interfaces.RealInput v(unit="V") "Voltage p.v - n.v";
  SI.Current i "Current through the source from p to n";
equation
  // the pins are held at the input voltage
  v = p.v - n.v;
  // the current passes through the source
  p.i + n.i = 0;
  i = p.i;
end SignalVoltage;
