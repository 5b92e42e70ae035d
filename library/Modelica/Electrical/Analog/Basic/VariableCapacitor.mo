within Modelica.Electrical.Analog.Basic;
model VariableCapacitor "Capacitor with the capacitance given by an input signal (the charge is the state)"
  extends Interfaces.OnePort;
  Modelica.Blocks.Interfaces.RealInput C(unit="F") "Capacitance";
  parameter SI.Capacitance Cmin = Modelica.Constants.eps "Lower bound of the capacitance used";
  SI.ElectricCharge Q "Stored charge";
  parameter SI.Voltage IC = 0 "Initial voltage, used if UIC = true";
  parameter Boolean UIC = false "If true, the voltage starts at IC";
initial equation
  if UIC then
    v = IC;
  end if;
equation
  assert(C >= 0, "VariableCapacitor: the capacitance input must not be negative");
  // charge = capacitance times voltage (capacitance bounded away from zero)
  Q = noEvent(max(C, Cmin))*v;
  // the current changes the charge (also when C varies)
  i = der(Q);
end VariableCapacitor;
