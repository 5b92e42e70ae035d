within Modelica.Electrical.Analog.Semiconductors;
model Diode "Shockley diode with a parallel ohmic leakage, optionally temperature dependent"
  extends Modelica.Electrical.Analog.Interfaces.OnePort;
  parameter SI.Current Ids = 1e-6 "Saturation current";
  parameter Boolean useTemperatureDependency = false
    "If true, the thermal voltage and the saturation current follow the heat port's temperature; else Vt is used"
    annotation(Evaluate=true);
  parameter SI.Voltage Vt = 0.04 "Thermal voltage k*T/(q*n), used without temperature dependency";
  parameter Real Maxexp(final min=Modelica.Constants.small) = 15
    "Exponent above which the exponential is continued linearly";
  parameter SI.Resistance R = 1e8 "Parallel (leakage) resistance";
  parameter Real EG = 1.11 "Activation energy (band gap) in eV";
  parameter Real N = 1 "Emission coefficient";
  parameter SI.Temperature TNOM = 300.15 "Temperature at which Ids was measured";
  parameter Real XTI = 3 "Temperature exponent of the saturation current";
  extends Modelica.Electrical.Analog.Interfaces.ConditionalHeatPort(useHeatPort=useTemperatureDependency);
  // start: a guess near k*T/q at room temperature, so that an initialization that starts
  // from the start values does not divide by a zero thermal voltage in aux
  SI.Voltage vt_t(start=0.025) "Thermal voltage k*T/q at the device temperature";
  SI.Current id "Current of the ideal junction";
protected
  SI.Temperature htemp "Device temperature";
  Real aux "Exponent of the band-gap factor of the saturation current";
  Real auxp "Band-gap factor exp(aux) of the saturation current";
equation
  assert(T_heatPort > 0, "Diode: the temperature must be positive");
  htemp = T_heatPort;
  // thermal voltage from the device temperature
  vt_t = k*htemp/q;
  if useTemperatureDependency then
    // Shockley junction with emission coefficient N at the device temperature
    id = Ids*(exlin(v/(N*vt_t), Maxexp) - 1);
    // saturation current scaled by (T/TNOM)^(XTI/N)*exp(...) (SPICE law), plus leakage
    i = id*pow(htemp/TNOM, XTI/N)*auxp + v/R;
  else
    // Shockley junction with the fixed thermal voltage Vt, plus leakage
    id = Ids*(exlin(v/Vt, Maxexp) - 1);
    i = smooth(1, id + v/R);
  end if;
  // band-gap factor of the saturation current's temperature law
  aux = (htemp/TNOM - 1)*EG/(N*vt_t);
  auxp = exp(aux);
  // the power taken by the diode becomes heat
  LossPower = i*v;
end Diode;
