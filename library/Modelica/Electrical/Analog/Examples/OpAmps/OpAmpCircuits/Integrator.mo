within Modelica.Electrical.Analog.Examples.OpAmps.OpAmpCircuits;
model Integrator "Inverting integrator: input resistor R, feedback capacitor C"
  extends PartialOpAmp(v2(start=0));
  import Modelica.Constants.pi;
  parameter Real k(final min=0) = 1 "Amplification at frequency f";
  parameter SI.Frequency f "Frequency at which the amplification is k";
  parameter SI.Resistance R = 1000 "Resistance at the inverting input";
  parameter SI.Capacitance C = 1/k/(2*pi*f*R) "Capacitance that gives amplification k at f (|1/(2*pi*f*R*C)| = k)";
  SI.Voltage v(start=0) = c.v "Capacitor voltage (the state)";
  Modelica.Electrical.Analog.Basic.Capacitor c(final C=C) "Feedback capacitor";
  Modelica.Electrical.Analog.Basic.Resistor r(final R=R) "Input resistor";
equation
  // the two negative pins share the reference potential, which is the non-inverting input
  connect(n1, n2);
  connect(opAmp.out, p2);
  connect(n1, opAmp.in_p);
  // input current through r charges c: der(v_out) = -v_in/(R*C) while the output is not clipped
  connect(r.p, p1);
  connect(r.n, opAmp.in_n);
  connect(opAmp.in_n, c.n);
  connect(opAmp.out, c.p);
end Integrator;
