within Modelica.Electrical.Analog.Examples;
model SeriesResonance "Series RLC circuits swept in frequency through their resonance"
  extends Modelica.Icons.Example;
  import Modelica.Constants.pi;
  Sources.SineVoltageVariableFrequencyAndAmplitude sineVoltage(useConstantAmplitude=true, phi(fixed=true))
    "Sine source of 1 V whose frequency follows the ramp";
  Basic.Ground ground1 "Ground of the sine circuit";
  Basic.Resistor resistor1(R=0.5) "Resistance of the sine circuit";
  Basic.Inductor inductor1(i(fixed=true), L=0.1/(2*pi)) "Inductance of the sine circuit";
  Basic.Capacitor capacitor1(v(fixed=true), C=0.001/(2*pi)) "Capacitance of the sine circuit";
  Sensors.CurrentSensor currentSensor1 "Current of the sine circuit";
  Blocks.Sources.Ramp ramp(height=200, duration=1, offset=0, startTime=0)
    "Frequency rising from 0 to 200 Hz in 1 s";
  Sources.CosineVoltageVariableFrequencyAndAmplitude cosineVoltage(useConstantAmplitude=true, phi(fixed=true))
    "Cosine source of 1 V whose frequency follows the ramp";
  Basic.Ground ground2 "Ground of the cosine circuit";
  Basic.Resistor resistor2(R=0.5) "Resistance of the cosine circuit";
  Basic.Inductor inductor2(i(fixed=true), L=0.1/(2*pi)) "Inductance of the cosine circuit";
  Basic.Capacitor capacitor2(v(fixed=true), C=0.001/(2*pi)) "Capacitance of the cosine circuit";
  Sensors.CurrentSensor currentSensor2 "Current of the cosine circuit";
equation
  // sine circuit: source, L, C, R and the current sensor in series
  connect(sineVoltage.p, inductor1.p);
  connect(inductor1.n, capacitor1.p);
  connect(capacitor1.n, resistor1.p);
  connect(currentSensor1.p, resistor1.n);
  connect(ground1.p, currentSensor1.n);
  connect(sineVoltage.n, ground1.p);
  // cosine circuit, the same elements
  connect(cosineVoltage.p, inductor2.p);
  connect(inductor2.n, capacitor2.p);
  connect(capacitor2.n, resistor2.p);
  connect(currentSensor2.p, resistor2.n);
  connect(ground2.p, currentSensor2.n);
  connect(cosineVoltage.n, ground2.p);
  // both sources sweep their frequency with the ramp
  connect(ramp.y, sineVoltage.f);
  connect(ramp.y, cosineVoltage.f);
  annotation(experiment(StopTime=1.0, Interval=0.0001),
    Documentation(info="<html><p>L = 0.1/(2 pi) H and C = 0.001/(2 pi) F resonate at 100 Hz; the
frequency sweep from 0 to 200 Hz passes the resonance at t = 0.5 s, where the current peaks at
2 A (1 V over 0.5 Ohm).</p></html>"));
end SeriesResonance;
