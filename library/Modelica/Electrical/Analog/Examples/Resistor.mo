within Modelica.Electrical.Analog.Examples;
model Resistor "Resistor heated by its losses, whose resistance rises with temperature"
  extends Modelica.Icons.Example;
  Basic.Resistor resistor(R=100, alpha=1e-3, T_ref=293.15, i(start=0), useHeatPort=true)
    "Temperature-dependent resistor with heat port";
  Modelica.Electrical.Analog.Basic.Ground G "Ground";
  Modelica.Electrical.Analog.Sources.SineVoltage SineVoltage1(V=220, f=1) "Sine of 220 V amplitude";
  Modelica.Thermal.HeatTransfer.Components.ThermalConductor thermalConductor(G=50)
    "Thermal conductance from the resistor to the ambient";
  Thermal.HeatTransfer.Celsius.FixedTemperature fixedTemperature(T=20) "Ambient at 20 degC";
equation
  // electrical circuit
  connect(SineVoltage1.p, resistor.p);
  connect(G.p, resistor.n);
  connect(SineVoltage1.n, G.p);
  // thermal path of the losses (no heat capacity: the temperature follows the losses)
  connect(resistor.heatPort, thermalConductor.port_a);
  connect(thermalConductor.port_b, fixedTemperature.port);
  annotation(experiment(StopTime=5),
    Documentation(info="<html><p>The losses heat the resistor above ambient through a conductance
of 50 W/K; with alpha = 1e-3 1/K its resistance rises accordingly, so current and losses follow a
nonlinear algebraic system (no states).</p></html>"));
end Resistor;
