within Modelica.Electrical.Analog.Sensors;
model VoltageSensor "Ideal sensor of the voltage between two pins"
  extends Modelica.Icons.RoundSensor;
  Modelica.Electrical.Analog.Interfaces.PositivePin p "Positive pin";
  Modelica.Electrical.Analog.Interfaces.NegativePin n "Negative pin";
  Modelica.Blocks.Interfaces.RealOutput v(unit="V") "Voltage p.v - n.v";
equation
  // an ideal voltmeter draws no current
  p.i = 0;
  n.i = 0;
  v = p.v - n.v;
end VoltageSensor;
