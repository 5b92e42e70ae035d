within Modelica.Electrical.Analog.Sources;
model StepVoltage "Voltage source: offset, stepping up by V at startTime"
  parameter SI.Voltage V(start=1) "Height of the step";
  extends Modelica.Electrical.Analog.Interfaces.VoltageSource(
    redeclare Modelica.Blocks.Sources.Step signalSource(final height=V));
end StepVoltage;
