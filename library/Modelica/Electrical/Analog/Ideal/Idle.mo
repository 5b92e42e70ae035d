within Modelica.Electrical.Analog.Ideal;
model Idle "Open circuit: no current through it"
  extends Modelica.Electrical.Analog.Interfaces.OnePort;
equation
  // no current between the pins
  i = 0;
end Idle;
