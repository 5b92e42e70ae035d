within Modelica.Electrical.Analog.Interfaces;
partial model AbsoluteSensor "Sensor of a quantity at one pin, given as a Real output"
  extends Modelica.Icons.RoundSensor;
  PositivePin p "Pin at which the quantity is measured";
  Modelica.Blocks.Interfaces.RealOutput y "Measured quantity";
end AbsoluteSensor;
