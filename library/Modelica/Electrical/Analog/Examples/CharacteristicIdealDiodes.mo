within Modelica.Electrical.Analog.Examples;
model CharacteristicIdealDiodes "Three ideal diodes with different on-resistance, off-conductance and knee voltage"
  extends Modelica.Icons.Example;
  Modelica.Electrical.Analog.Ideal.IdealDiode Ideal(Ron=0, Goff=0, Vknee=0)
    "Ideal switch characteristic (no resistance, no leakage, no threshold)";
  Modelica.Electrical.Analog.Ideal.IdealDiode With_Ron_Goff(Ron=0.1, Goff=0.1, Vknee=0)
    "With on-resistance and off-conductance";
  Modelica.Electrical.Analog.Ideal.IdealDiode With_Ron_Goff_Vknee(Ron=0.2, Goff=0.2, Vknee=5)
    "With on-resistance, off-conductance and a 5 V threshold";
  Modelica.Electrical.Analog.Sources.SineVoltage SineVoltage1(V=10, offset=-9, f=1)
    "Sine of 10 V around -9 V, for the diode with Ron and Goff";
  Modelica.Electrical.Analog.Basic.Ground Ground1 "Ground";
  Modelica.Electrical.Analog.Basic.Resistor R1(R=1e-3) "Current-sensing resistor of Ideal";
  Modelica.Electrical.Analog.Basic.Resistor R2(R=1e-3) "Current-sensing resistor of With_Ron_Goff";
  Modelica.Electrical.Analog.Basic.Resistor R3(R=1e-3) "Current-sensing resistor of With_Ron_Goff_Vknee";
  Modelica.Electrical.Analog.Sources.SineVoltage SineVoltage2(V=10, offset=0, f=1) "Sine of 10 V for Ideal";
  Modelica.Electrical.Analog.Sources.SineVoltage SineVoltage3(V=10, offset=0, f=1)
    "Sine of 10 V for With_Ron_Goff_Vknee";
equation
  // each source drives one diode in series with a small resistor to ground
  connect(SineVoltage2.p, Ideal.p);
  connect(Ideal.n, R1.p);
  connect(SineVoltage1.p, With_Ron_Goff.p);
  connect(With_Ron_Goff.n, R2.p);
  connect(With_Ron_Goff_Vknee.p, SineVoltage3.p);
  connect(With_Ron_Goff_Vknee.n, R3.p);
  // common ground
  connect(R1.n, R2.n);
  connect(R2.n, R3.n);
  connect(R3.n, Ground1.p);
  connect(Ground1.p, SineVoltage1.n);
  connect(SineVoltage2.n, Ground1.p);
  connect(SineVoltage3.n, Ground1.p);
  annotation(experiment(StopTime=1),
    Documentation(info="<html><p>Plot each diode's current (the current of its resistor) against its
voltage <code>v</code> to see the three piecewise linear characteristics.</p></html>"));
end CharacteristicIdealDiodes;
