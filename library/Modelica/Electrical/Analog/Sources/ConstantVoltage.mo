within Modelica.Electrical.Analog.Sources;
model ConstantVoltage "Ideal source of constant voltage"
  parameter SI.Voltage V(start=1) "Voltage p.v - n.v";
  extends Modelica.Electrical.Analog.Interfaces.OnePort;
equation
  // constant voltage whatever the current
  v = V;
end ConstantVoltage;
