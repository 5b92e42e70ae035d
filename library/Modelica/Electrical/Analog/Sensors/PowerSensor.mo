within Modelica.Electrical.Analog.Sensors;
model PowerSensor "Ideal sensor of the power v*i, with a current path and a voltage path"
  extends Modelica.Icons.RoundSensor;
  Modelica.Electrical.Analog.Interfaces.PositivePin pc "Positive pin of the current path";
  Modelica.Electrical.Analog.Interfaces.NegativePin nc "Negative pin of the current path";
  Modelica.Electrical.Analog.Interfaces.PositivePin pv "Positive pin of the voltage path";
  Modelica.Electrical.Analog.Interfaces.NegativePin nv "Negative pin of the voltage path";
  Modelica.Blocks.Interfaces.RealOutput power(unit="W") "Instantaneous power, voltage of pv-nv times current pc-nc";
  Modelica.Electrical.Analog.Sensors.VoltageSensor voltageSensor "Measures the voltage of the voltage path";
  Modelica.Electrical.Analog.Sensors.CurrentSensor currentSensor "Measures the current of the current path";
equation
  // power is voltage times current (the MSL multiplies with a Blocks.Math.Product block)
  power = voltageSensor.v*currentSensor.i;
  connect(pv, voltageSensor.p);
  connect(voltageSensor.n, nv);
  connect(pc, currentSensor.p);
  connect(currentSensor.n, nc);
end PowerSensor;
