within Modelica.Electrical.Analog.Examples;
model Rectifier "Six-pulse (B6) diode bridge on a three-phase line, feeding a DC link with a constant-current load"
  extends Modelica.Icons.Example;
  import Modelica.Electrical.Analog.Ideal;
  parameter SI.Voltage VAC = 400 "RMS line-to-line voltage of the supply";
  parameter SI.Frequency f = 50 "Line frequency";
  parameter SI.Inductance LAC = 60E-6 "Line inductance per phase";
  parameter SI.Resistance Ron = 1E-3 "Diode resistance when conducting";
  parameter SI.Conductance Goff = 1E-3 "Diode conductance when blocking";
  parameter SI.Voltage Vknee = 2 "Diode threshold voltage";
  parameter SI.Capacitance CDC = 15E-3 "DC-link capacitance (two capacitors of 2*CDC in series)";
  parameter SI.Current IDC = 500 "Load current";
  output SI.Voltage uDC "DC-link voltage";
  output SI.Current iAC[3] "Line currents";
  output SI.Voltage uAC[3] "Line-to-line voltages at the bridge";
  output SI.Power Losses "Total losses of the diodes";
  // phase voltages: amplitude VAC*sqrt(2/3), 120 degrees apart
  Modelica.Electrical.Analog.Sources.SineVoltage SineVoltage1(f=f, V=VAC*sqrt(2/3)) "Phase 1";
  Modelica.Electrical.Analog.Sources.SineVoltage SineVoltage2(f=f, phase=-2/3*Modelica.Constants.pi,
    V=VAC*sqrt(2/3)) "Phase 2";
  Modelica.Electrical.Analog.Sources.SineVoltage SineVoltage3(f=f, phase=-4/3*Modelica.Constants.pi,
    V=VAC*sqrt(2/3)) "Phase 3";
  Modelica.Electrical.Analog.Basic.Inductor Inductor1(L=LAC) "Line inductance of phase 1";
  Modelica.Electrical.Analog.Basic.Inductor Inductor2(L=LAC, i(start=0, fixed=true)) "Line inductance of phase 2";
  Modelica.Electrical.Analog.Basic.Inductor Inductor3(L=LAC, i(start=0, fixed=true)) "Line inductance of phase 3";
  Ideal.IdealDiode IdealDiode1(Ron=Ron, Goff=Goff, Vknee=Vknee) "Upper diode of phase 1";
  Ideal.IdealDiode IdealDiode2(Ron=Ron, Goff=Goff, Vknee=Vknee) "Upper diode of phase 2";
  Ideal.IdealDiode IdealDiode3(Ron=Ron, Goff=Goff, Vknee=Vknee) "Upper diode of phase 3";
  Ideal.IdealDiode IdealDiode4(Ron=Ron, Goff=Goff, Vknee=Vknee) "Lower diode of phase 1";
  Ideal.IdealDiode IdealDiode5(Ron=Ron, Goff=Goff, Vknee=Vknee) "Lower diode of phase 2";
  Ideal.IdealDiode IdealDiode6(Ron=Ron, Goff=Goff, Vknee=Vknee) "Lower diode of phase 3";
  Modelica.Electrical.Analog.Basic.Capacitor Capacitor1(C=2*CDC) "Upper DC-link capacitor";
  Modelica.Electrical.Analog.Basic.Capacitor Capacitor2(C=2*CDC) "Lower DC-link capacitor";
  Modelica.Electrical.Analog.Basic.Ground Ground1 "Ground at the DC-link midpoint";
  Modelica.Electrical.Analog.Sources.SignalCurrent SignalCurrent1 "DC load";
  Modelica.Blocks.Sources.Constant Constant1(k=IDC) "Load current";
initial equation
  // both capacitors start at half the peak line-to-line voltage
  Capacitor1.v = VAC*sqrt(2)/2;
  Capacitor2.v = VAC*sqrt(2)/2;
equation
  uDC = Capacitor1.v + Capacitor2.v;
  iAC = {Inductor1.i, Inductor2.i, Inductor3.i};
  uAC[1] = Inductor1.n.v - Inductor2.n.v;
  uAC[2] = Inductor2.n.v - Inductor3.n.v;
  uAC[3] = Inductor3.n.v - Inductor1.n.v;
  Losses = IdealDiode1.v*IdealDiode1.i + IdealDiode2.v*IdealDiode2.i + IdealDiode3.v*IdealDiode3.i
    + IdealDiode4.v*IdealDiode4.i + IdealDiode5.v*IdealDiode5.i + IdealDiode6.v*IdealDiode6.i;
  // star point of the supply
  connect(SineVoltage1.n, SineVoltage2.n);
  connect(SineVoltage2.n, SineVoltage3.n);
  // phases through their line inductances to the bridge legs
  connect(SineVoltage1.p, Inductor1.p);
  connect(SineVoltage2.p, Inductor2.p);
  connect(SineVoltage3.p, Inductor3.p);
  connect(Inductor1.n, IdealDiode1.p);
  connect(Inductor2.n, IdealDiode2.p);
  connect(Inductor3.n, IdealDiode3.p);
  // each leg: upper diode from the phase to the positive rail, lower diode from the negative rail
  connect(IdealDiode1.p, IdealDiode4.n);
  connect(IdealDiode2.p, IdealDiode5.n);
  connect(IdealDiode3.p, IdealDiode6.n);
  connect(IdealDiode1.n, IdealDiode2.n);
  connect(IdealDiode2.n, IdealDiode3.n);
  connect(IdealDiode4.p, IdealDiode5.p);
  connect(IdealDiode5.p, IdealDiode6.p);
  // DC link: two capacitors in series, grounded midpoint, load between the rails
  connect(IdealDiode3.n, Capacitor1.p);
  connect(Capacitor2.n, IdealDiode6.p);
  connect(Capacitor1.n, Capacitor2.p);
  connect(Capacitor2.p, Ground1.p);
  connect(Capacitor1.p, SignalCurrent1.p);
  connect(SignalCurrent1.n, Capacitor2.n);
  connect(Constant1.y, SignalCurrent1.i);
  annotation(experiment(StopTime=0.1, Interval=1e-005),
    Documentation(info="<html><p>Three-phase diode bridge with line inductances. The DC link is two
capacitors in series with a grounded midpoint and a constant 500 A load. The diodes commutate
six times per line period.</p></html>"));
end Rectifier;
