within Modelica.Electrical.Analog.Basic;
model Capacitor "Linear capacitor"
  extends Interfaces.OnePort(v(start=0));
  parameter SI.Capacitance C(start=1) "Capacitance";
equation
  // the current charges the capacitor: i = dq/dt with q = C*v
  i = C*der(v);
end Capacitor;
