within Modelica.Electrical.Analog.Interfaces;
partial model VoltageSource "Voltage source whose voltage is the output of a replaceable signal block"
  extends OnePort;
  parameter SI.Voltage offset = 0 "Voltage before startTime, added to the signal afterwards";
  parameter SI.Time startTime = 0 "Time at which the signal starts";
  replaceable Modelica.Blocks.Interfaces.SignalSource signalSource(
    final offset=offset, final startTime=startTime) "Time function of the voltage";
equation
  // the voltage across the pins follows the signal
  v = signalSource.y;
end VoltageSource;
