within Modelica.Thermal.HeatTransfer.Examples;
model TwoMasses "Two bodies at different temperatures exchanging heat through a conductor"
  extends Modelica.Icons.Example;
  // Parameters derived from the reference result: mass1.T(0) = 373.15 K, mass2.T(0) = 273.15 K;
  // mass1.T + mass2.T stays 646.30 K (equal capacities), and the difference decays as
  // 100 K*exp(-t/tau) with 1/tau = G*(1/C1 + 1/C2) = 1.3333 1/s (26.36 K at t = 1 s), while the
  // initial slope is G/C1*100 K = 66.67 K/s. Hence C1 = C2 = 15 J/K and G = 10 W/K.
  parameter SI.Temperature T_final_K(fixed=false) "Temperature both bodies approach (computed at initialization)";
  Modelica.Thermal.HeatTransfer.Components.HeatCapacitor mass1(C=15, T(start=373.15, fixed=true)) "Hot body";
  Modelica.Thermal.HeatTransfer.Components.HeatCapacitor mass2(C=15, T(start=273.15, fixed=true)) "Cold body";
  Modelica.Thermal.HeatTransfer.Components.ThermalConductor conduction(G=10) "Conduction between the bodies";
  Modelica.Thermal.HeatTransfer.Celsius.TemperatureSensor Tsensor1 "Temperature of mass1 in degC";
  Modelica.Thermal.HeatTransfer.Celsius.TemperatureSensor Tsensor2 "Temperature of mass2 in degC";
initial equation
  // energy is conserved: the final common temperature is the capacity-weighted mean
  T_final_K = (mass1.C*mass1.T + mass2.C*mass2.T)/(mass1.C + mass2.C);
equation
  connect(mass1.port, conduction.port_a);
  connect(conduction.port_b, mass2.port);
  connect(mass1.port, Tsensor1.port);
  connect(mass2.port, Tsensor2.port);
  annotation(experiment(StopTime=1.0, Interval=0.001),
    Documentation(info="<html><p>Heat flows from the hot to the cold body until both reach
T_final_K, the capacity-weighted mean of the start temperatures (323.15 K here).</p></html>"));
end TwoMasses;
