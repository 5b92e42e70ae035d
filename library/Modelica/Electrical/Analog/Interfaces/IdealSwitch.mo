within Modelica.Electrical.Analog.Interfaces;
partial model IdealSwitch
  "Piecewise linear switch: resistance Ron when closed, conductance Goff when open; the state off is set by the extending class"
  extends OnePort;
  parameter SI.Resistance Ron(final min=0) = 1e-5 "Resistance when closed";
  parameter SI.Conductance Goff(final min=0) = 1e-5 "Conductance when open";
  extends ConditionalHeatPort(final T=293.15);
protected
  Boolean off "True while the switch is open";
  // Curve parameter as in IdealSemiconductor (knee at the origin), so that Ron = 0 or
  // Goff = 0 keep the equations regular.
  Real s(final unit="1") "Curve parameter of the characteristic";
  constant SI.Voltage unitVoltage = 1 "One volt, to give s the unit 1";
  constant SI.Current unitCurrent = 1 "One ampere, to give s the unit 1";
equation
  // open: v = s, i = Goff*s; closed: v = Ron*s, i = s
  v = (s*unitCurrent)*(if off then 1 else Ron);
  i = (s*unitVoltage)*(if off then Goff else 1);
  // all electrical power taken by the switch becomes heat
  LossPower = v*i;
end IdealSwitch;
