within Modelica.Electrical.Analog.Sensors;
model CurrentSensor "Ideal sensor of the current through a branch, inserted in series"
  extends Modelica.Icons.RoundSensor;
  Modelica.Electrical.Analog.Interfaces.PositivePin p "Positive pin (current enters here)";
  Modelica.Electrical.Analog.Interfaces.NegativePin n "Negative pin";
  Modelica.Blocks.Interfaces.RealOutput i(unit="A") "Current from p to n";
equation
  // an ideal ammeter has no voltage drop
  p.v = n.v;
  // the current passes through from p to n
  p.i = i;
  n.i = -i;
end CurrentSensor;
