within Modelica.Electrical.Analog.Sources;
model TrapezoidVoltage "Voltage source: periodic trapezoid (rise, high, fall, low) on top of an offset"
  parameter SI.Voltage V(start=1) "Height of the trapezoid above the offset";
  parameter SI.Time rising(final min=0, start=0) "Duration of the rising edge";
  parameter SI.Time width(final min=0, start=0.5) "Duration at the high value";
  parameter SI.Time falling(final min=0, start=0) "Duration of the falling edge";
  parameter SI.Time period(final min=Modelica.Constants.small, start=1) "Time from one trapezoid to the next";
  parameter Integer nperiod(start=-1) "Number of periods (< 0: infinitely many)";
  extends Modelica.Electrical.Analog.Interfaces.VoltageSource(
    redeclare Modelica.Blocks.Sources.Trapezoid signalSource(final amplitude=V, final rising=rising,
      final width=width, final falling=falling, final period=period, final nperiod=nperiod));
end TrapezoidVoltage;
