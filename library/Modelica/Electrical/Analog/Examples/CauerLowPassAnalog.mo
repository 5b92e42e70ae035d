within Modelica.Electrical.Analog.Examples;
model CauerLowPassAnalog "Fifth-order Cauer (elliptic) low-pass filter of inductors and capacitors, step response"
  extends Modelica.Icons.Example;
  parameter SI.Inductance l1 = 1.304 "Filter coefficient l1 (inductance of L1)";
  parameter SI.Inductance l2 = 0.8586 "Filter coefficient l2 (inductance of L2)";
  parameter SI.Capacitance c1 = 1.072 "Filter coefficient c1 (capacitance of C1)";
  parameter SI.Capacitance c2 = 1/(1.704992^2*l1)
    "Filter coefficient c2: C2 resonates with L1 at the first zero of transmission, 1.704992 rad/s";
  parameter SI.Capacitance c3 = 1.682 "Filter coefficient c3 (capacitance of C3)";
  parameter SI.Capacitance c4 = 1/(1.179945^2*l2)
    "Filter coefficient c4: C4 resonates with L2 at the second zero of transmission, 1.179945 rad/s";
  parameter SI.Capacitance c5 = 0.7262 "Filter coefficient c5 (capacitance of C5)";
  Modelica.Electrical.Analog.Basic.Ground G "Ground";
  Modelica.Electrical.Analog.Basic.Capacitor C1(C=c1, v(start=0, fixed=true)) "First shunt capacitor";
  Modelica.Electrical.Analog.Basic.Capacitor C2(C=c2) "Capacitor parallel to L1";
  Modelica.Electrical.Analog.Basic.Capacitor C3(C=c3, v(start=0, fixed=true)) "Second shunt capacitor";
  Modelica.Electrical.Analog.Basic.Capacitor C4(C=c4) "Capacitor parallel to L2";
  Modelica.Electrical.Analog.Basic.Capacitor C5(C=c5, v(start=0, fixed=true)) "Third shunt capacitor";
  Modelica.Electrical.Analog.Basic.Inductor L1(L=l1, i(start=0, fixed=true)) "First series inductor";
  Modelica.Electrical.Analog.Basic.Inductor L2(L=l2, i(start=0, fixed=true)) "Second series inductor";
  Modelica.Electrical.Analog.Basic.Resistor R1(R=1) "Source resistance";
  Modelica.Electrical.Analog.Basic.Resistor R2(R=1) "Load resistance";
  Modelica.Electrical.Analog.Sources.StepVoltage V(startTime=1, offset=0, V=1) "Unit step at t = 1 s";
equation
  // source with its internal resistance
  connect(R1.p, V.p);
  connect(V.n, G.p);
  // node 1: R1, C1, and the L1 || C2 branch
  connect(R1.n, C1.p);
  connect(L1.p, C1.p);
  connect(L1.p, C2.p);
  // node 2: L1 || C2, C3, and the L2 || C4 branch
  connect(L1.n, C2.n);
  connect(C2.n, C3.p);
  connect(C2.n, C4.p);
  connect(C2.n, L2.p);
  // node 3: L2 || C4, C5 and the load
  connect(L2.n, C4.n);
  connect(C4.n, C5.p);
  connect(C4.n, R2.p);
  // common ground of the shunt elements and the load
  connect(C1.n, G.p);
  connect(C1.n, C3.n);
  connect(C1.n, C5.n);
  connect(R2.n, C1.n);
  annotation(experiment(StopTime=60),
    Documentation(info="<html><p>A ladder of three shunt capacitors and two series LC tanks between
a 1 Ohm source and a 1 Ohm load: a fifth-order elliptic low-pass filter. The input steps from 0 to
1 V at t = 1 s; the capacitor voltages and inductor currents show the ringing step response.</p></html>"));
end CauerLowPassAnalog;
