within Modelica.Electrical.Analog.Ideal;
model IdealOpAmp "Ideal operational amplifier as a nullator (input port) and norator (output port)"
  SI.Voltage v1 "Voltage of the input port, p1.v - n1.v";
  SI.Voltage v2 "Voltage of the output port, p2.v - n2.v";
  SI.Current i1 "Current into p1";
  SI.Current i2 "Current into p2";
  Modelica.Electrical.Analog.Interfaces.PositivePin p1 "Positive pin of the input port";
  Modelica.Electrical.Analog.Interfaces.NegativePin n1 "Negative pin of the input port";
  Modelica.Electrical.Analog.Interfaces.PositivePin p2 "Positive pin of the output port";
  Modelica.Electrical.Analog.Interfaces.NegativePin n2 "Negative pin of the output port";
equation
  // port voltages
  v1 = p1.v - n1.v;
  v2 = p2.v - n2.v;
  // each port passes its current through
  p1.i + n1.i = 0;
  p2.i + n2.i = 0;
  i1 = p1.i;
  i2 = p2.i;
  // nullator: neither voltage nor current at the input; the norator (output) is then
  // whatever the circuit needs, which is why v2 and i2 have no equation of their own
  v1 = 0;
  i1 = 0;
end IdealOpAmp;
