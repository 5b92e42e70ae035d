within Modelica.Thermal.HeatTransfer.Examples;
model ControlledTemperature "Temperature of a heating resistor held by an on-off controller"
  extends Modelica.Icons.Example;
  parameter SI.Temperature TAmb(displayUnit="degC") = 293.15 "Ambient temperature";
  parameter SI.TemperatureDifference TDif = 2 "Width of the controller's band around the reference";
  output SI.Temperature TRes(displayUnit="degC") = resistor.T_heatPort "Temperature of the heater";
  Modelica.Electrical.Analog.Basic.Ground ground "Electrical reference";
  Modelica.Electrical.Analog.Sources.ConstantVoltage constantVoltage(V=10) "Supply of the heater";
  Modelica.Thermal.HeatTransfer.Components.HeatCapacitor heatCapacitor(C=1, T(start=TAmb, fixed=true))
    "Heat capacity of the heater, at ambient temperature at the start";
  Modelica.Electrical.Analog.Basic.Resistor resistor(R=10, T_ref=293.15, alpha=1/255, useHeatPort=true)
    "Heater: resistance rising with its temperature";
  Modelica.Thermal.HeatTransfer.Sources.FixedTemperature fixedTemperature(T=TAmb) "Ambient";
  Modelica.Thermal.HeatTransfer.Celsius.TemperatureSensor temperatureSensor "Heater temperature in degC";
  Modelica.Thermal.HeatTransfer.Components.ThermalConductor thermalConductor(G=0.1)
    "Heat loss of the heater to ambient";
  Modelica.Electrical.Analog.Ideal.IdealOpeningSwitch idealSwitch "Switches the supply of the heater";
  Modelica.Blocks.Sources.Ramp ramp(height=25, duration=6, offset=25, startTime=2)
    "Reference temperature in degC: 25 degC, rising to 50 degC between t = 2 s and 8 s";
  Modelica.Blocks.Logical.OnOffController onOffController(bandwidth=TDif)
    "True while the heater is too cold";
  Modelica.Blocks.Logical.Not logicalNot "The switch opens while the controller says off";
equation
  // electrical circuit: source, switch and heater in series, grounded
  connect(constantVoltage.n, resistor.n);
  connect(constantVoltage.n, ground.p);
  connect(constantVoltage.p, idealSwitch.p);
  connect(idealSwitch.n, resistor.p);
  // thermal network: the heater's losses heat its capacity and flow to ambient
  connect(resistor.heatPort, thermalConductor.port_a);
  connect(thermalConductor.port_b, fixedTemperature.port);
  connect(resistor.heatPort, temperatureSensor.port);
  connect(resistor.heatPort, heatCapacitor.port);
  // control loop
  connect(ramp.y, onOffController.reference);
  connect(temperatureSensor.T, onOffController.u);
  connect(onOffController.y, logicalNot.u);
  connect(logicalNot.y, idealSwitch.control);
  annotation(experiment(StopTime=10, Interval=0.001),
    Documentation(info="<html><p>A 10 V source heats a resistor of 10 Ohm at 20 degC with
temperature coefficient 1/255 1/K; its capacity of 1 J/K loses heat to 20 degC ambient through
0.1 W/K. An on-off controller with a band of 2 K switches the supply to hold the reference,
which rises from 25 degC to 50 degC between 2 s and 8 s.</p></html>"));
end ControlledTemperature;
