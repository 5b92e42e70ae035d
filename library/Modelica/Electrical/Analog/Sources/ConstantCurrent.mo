within Modelica.Electrical.Analog.Sources;
model ConstantCurrent "Ideal source of constant current"
  parameter SI.Current I(start=1) "Current from p to n through the source";
  extends Modelica.Electrical.Analog.Interfaces.OnePort;
equation
  // constant current whatever the voltage
  i = I;
end ConstantCurrent;
