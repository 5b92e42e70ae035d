within Modelica.Electrical.Analog.Ideal;
model IdealClosingSwitch "Ideal switch that closes when the control input is true"
  extends Modelica.Electrical.Analog.Interfaces.IdealSwitch;
  Modelica.Blocks.Interfaces.BooleanInput control "true: p and n connected; false: switch open";
equation
  // the switch is open while the control signal is false
  off = not control;
end IdealClosingSwitch;
