within Modelica.Electrical.Analog.Sources;
model SignalCurrent "Ideal current source whose current is an input signal"
  Modelica.Electrical.Analog.Interfaces.PositivePin p "Positive pin";
  Modelica.Electrical.Analog.Interfaces.NegativePin n "Negative pin";
  Modelica.Blocks.Interfaces.RealInput i(unit="A") "Current through the source from p to n";
  SI.Voltage v "Voltage p.v - n.v";
equation
  v = p.v - n.v;
  // the input current enters at p and leaves at n
  p.i + n.i = 0;
  i = p.i;
end SignalCurrent;
