within Modelica.Electrical.Analog.Basic;
model VariableInductor "Inductor with the inductance given by an input signal (the flux is the state)"
  extends Interfaces.OnePort;
  Modelica.Blocks.Interfaces.RealInput L(unit="H") "Inductance";
  SI.MagneticFlux Psi "Linked magnetic flux";
  parameter SI.Inductance Lmin = Modelica.Constants.eps "Lower bound of the inductance used";
  parameter SI.Current IC = 0 "Initial current, used if UIC = true";
  parameter Boolean UIC = false "If true, the current starts at IC";
initial equation
  if UIC then
    i = IC;
  end if;
equation
  assert(L >= 0, "VariableInductor: the inductance input must not be negative");
  // flux = inductance times current (inductance bounded away from zero)
  Psi = noEvent(max(L, Lmin))*i;
  // Faraday's law (also when L varies)
  v = der(Psi);
end VariableInductor;
