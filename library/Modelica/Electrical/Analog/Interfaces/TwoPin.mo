within Modelica.Electrical.Analog.Interfaces;
partial model TwoPin "Component with a positive and a negative pin and the voltage between them"
  SI.Voltage v "Voltage across the component, p.v - n.v";
  PositivePin p "Positive pin";
  NegativePin n "Negative pin";
equation
  // the voltage is the potential difference between the pins
  v = p.v - n.v;
end TwoPin;
