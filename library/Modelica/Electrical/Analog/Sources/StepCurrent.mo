within Modelica.Electrical.Analog.Sources;
model StepCurrent "Current source: offset, stepping up by I at startTime"
  parameter SI.Current I(start=1) "Height of the step";
  extends Modelica.Electrical.Analog.Interfaces.CurrentSource(
    redeclare Modelica.Blocks.Sources.Step signalSource(final height=I));
end StepCurrent;
