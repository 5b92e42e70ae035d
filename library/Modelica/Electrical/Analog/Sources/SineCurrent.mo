within Modelica.Electrical.Analog.Sources;
model SineCurrent "Current source: offset plus I*sin(2*pi*f*(time - startTime) + phase) from startTime"
  parameter SI.Current I(start=1) "Amplitude";
  parameter SI.Angle phase = 0 "Phase at startTime";
  parameter SI.Frequency f(start=1) "Frequency";
  extends Modelica.Electrical.Analog.Interfaces.CurrentSource(
    redeclare Modelica.Blocks.Sources.Sine signalSource(final amplitude=I, final f=f, final phase=phase));
end SineCurrent;
