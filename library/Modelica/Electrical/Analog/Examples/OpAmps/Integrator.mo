within Modelica.Electrical.Analog.Examples.OpAmps;
model Integrator "Integrator circuit turning a symmetric trapezoid into a triangle-like wave"
  extends Modelica.Icons.Example;
  parameter SI.Voltage Vin = 5 "Amplitude of the input voltage";
  parameter SI.Frequency f = 10 "Frequency of the input voltage";
  Modelica.Electrical.Analog.Basic.Ground ground "Reference potential";
  Modelica.Electrical.Analog.Sensors.VoltageSensor vOut "Output voltage";
  Modelica.Electrical.Analog.Examples.OpAmps.OpAmpCircuits.Integrator integrator(k=2, f=f, v(fixed=true))
    "Integrator with amplification 2 at f, capacitor empty at t = 0";
  Modelica.Electrical.Analog.Sources.TrapezoidVoltage vIn(V=2*Vin, rising=0.2/f, width=0.3/f,
    falling=0.2/f, period=1/f, nperiod=-1, offset=-Vin, startTime=-(vIn.rising + vIn.width/2))
    "Input between -Vin and +Vin, centred so that t = 0 is the middle of a high phase";
equation
  connect(integrator.n1, ground.p);
  connect(integrator.p2, vOut.p);
  connect(integrator.n2, vOut.n);
  connect(vIn.p, integrator.p1);
  connect(vIn.n, integrator.n1);
  annotation(experiment(StartTime=0, StopTime=1, Tolerance=1e-006, Interval=0.001),
    Documentation(info="<html><p>While the input is +Vin the output falls at Vin/(R*C) = 2*pi*f*k*Vin;
from the middle of a high phase to the middle of the next edge the input's integral is
Vin*(0.15/f + 0.1/f/2) = 0.1 V.s here, so the output swings between -4*pi V and +4*pi V
(12.57 V, inside the 15 V supply).</p></html>"));
end Integrator;
