within Modelica.Electrical.Analog.Interfaces;
partial model CurrentSource "Current source whose current is the output of a replaceable signal block"
  extends OnePort;
  parameter SI.Current offset = 0 "Current before startTime, added to the signal afterwards";
  parameter SI.Time startTime = 0 "Time at which the signal starts";
  replaceable Modelica.Blocks.Interfaces.SignalSource signalSource(
    final offset=offset, final startTime=startTime) "Time function of the current";
equation
  // the current from p to n follows the signal
  i = signalSource.y;
end CurrentSource;
