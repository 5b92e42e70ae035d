within Modelica.Electrical.Analog.Interfaces;
partial model IdealSemiconductor
  "Piecewise linear semiconductor: conducting (resistance Ron) or blocking (conductance Goff), knee at Vknee"
  extends OnePort;
  parameter SI.Resistance Ron(final min=0) = 1e-5 "Resistance when conducting";
  parameter SI.Conductance Goff(final min=0) = 1e-5 "Conductance when blocking";
  parameter SI.Voltage Vknee(final min=0) = 0 "Threshold (knee) voltage";
  extends ConditionalHeatPort;
  Boolean off(start=true) "True while the device blocks";
protected
  // The characteristic is parametrized by s, the position along it measured from the knee
  // point (v, i) = (Vknee, Goff*Vknee): s < 0 on the blocking branch, s > 0 on the
  // conducting one. With this curve parameter the equations stay regular even for Ron = 0
  // or Goff = 0 (a vertical or horizontal branch).
  Real s(start=0, final unit="1") "Curve parameter of the characteristic";
  constant SI.Voltage unitVoltage = 1 "One volt, to give s the unit 1";
  constant SI.Current unitCurrent = 1 "One ampere, to give s the unit 1";
equation
  // voltage along the characteristic: slope 1 in s when blocking, Ron when conducting
  v = Vknee + (s*unitCurrent)*(if off then 1 else Ron);
  // current along the characteristic: Goff in s when blocking, slope 1 when conducting
  i = Goff*Vknee + (s*unitVoltage)*(if off then Goff else 1);
  // all electrical power taken by the device becomes heat
  LossPower = v*i;
end IdealSemiconductor;
