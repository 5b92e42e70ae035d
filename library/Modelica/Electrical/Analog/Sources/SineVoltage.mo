within Modelica.Electrical.Analog.Sources;
model SineVoltage "Voltage source: offset plus V*sin(2*pi*f*(time - startTime) + phase) from startTime"
  parameter SI.Voltage V(start=1) "Amplitude";
  parameter SI.Angle phase = 0 "Phase at startTime";
  parameter SI.Frequency f(start=1) "Frequency";
  extends Modelica.Electrical.Analog.Interfaces.VoltageSource(
    redeclare Modelica.Blocks.Sources.Sine signalSource(final amplitude=V, final f=f, final phase=phase));
end SineVoltage;
