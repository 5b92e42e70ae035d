within Modelica.Electrical.Analog.Sources;
model RampVoltage "Voltage source: offset, rising linearly by V during duration from startTime"
  parameter SI.Voltage V(start=1) "Total rise of the voltage";
  parameter SI.Time duration(min=Modelica.Constants.small, start=2) "Duration of the rise";
  extends Modelica.Electrical.Analog.Interfaces.VoltageSource(
    redeclare Modelica.Blocks.Sources.Ramp signalSource(final height=V, final duration=duration));
end RampVoltage;
