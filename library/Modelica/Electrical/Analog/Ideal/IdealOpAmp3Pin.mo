within Modelica.Electrical.Analog.Ideal;
model IdealOpAmp3Pin "Ideal operational amplifier with an input pair and one output pin (nullator-norator)"
  Modelica.Electrical.Analog.Interfaces.PositivePin in_p "Non-inverting input";
  Modelica.Electrical.Analog.Interfaces.NegativePin in_n "Inverting input";
  Modelica.Electrical.Analog.Interfaces.PositivePin out "Output";
equation
  // nullator: equal input potentials and no input currents; the output current and
  // potential are set by the external circuit
  in_p.v = in_n.v;
  in_p.i = 0;
  in_n.i = 0;
end IdealOpAmp3Pin;
