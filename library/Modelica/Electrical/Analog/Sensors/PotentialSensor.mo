within Modelica.Electrical.Analog.Sensors;
model PotentialSensor "Ideal sensor of the potential of a pin"
  extends Modelica.Icons.RoundSensor;
  Modelica.Electrical.Analog.Interfaces.PositivePin p "Measured pin";
  Modelica.Blocks.Interfaces.RealOutput phi(unit="V") "Potential of p";
equation
  // an ideal voltmeter draws no current
  p.i = 0;
  phi = p.v;
end PotentialSensor;
