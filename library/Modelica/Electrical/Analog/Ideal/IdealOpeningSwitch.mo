within Modelica.Electrical.Analog.Ideal;
model IdealOpeningSwitch "Ideal switch that opens when the control input is true"
  extends Modelica.Electrical.Analog.Interfaces.IdealSwitch;
  Modelica.Blocks.Interfaces.BooleanInput control "true: switch open; false: p and n connected";
equation
  // the control signal is the open state
  off = control;
end IdealOpeningSwitch;
