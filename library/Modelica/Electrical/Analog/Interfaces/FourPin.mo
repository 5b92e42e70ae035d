within Modelica.Electrical.Analog.Interfaces;
partial model FourPin "Component with two ports of two pins each (voltages and currents of both ports)"
  SI.Voltage v1 "Voltage of port 1, p1.v - n1.v";
  SI.Voltage v2 "Voltage of port 2, p2.v - n2.v";
  SI.Current i1 "Current into pin p1";
  SI.Current i2 "Current into pin p2";
  PositivePin p1 "Positive pin of port 1";
  NegativePin n1 "Negative pin of port 1";
  PositivePin p2 "Positive pin of port 2";
  NegativePin n2 "Negative pin of port 2";
equation
  // port voltages are potential differences
  v1 = p1.v - n1.v;
  v2 = p2.v - n2.v;
  // port currents are the currents entering at the positive pins
  i1 = p1.i;
  i2 = p2.i;
end FourPin;
