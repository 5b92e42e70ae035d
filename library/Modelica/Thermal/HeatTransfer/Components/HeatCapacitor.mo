within Modelica.Thermal.HeatTransfer.Components;
model HeatCapacitor "Body of uniform temperature storing heat (C*der(T) = heat flow in)"
  parameter SI.HeatCapacity C "Heat capacity (specific heat capacity times mass)";
  SI.Temperature T(start=293.15, displayUnit="degC") "Temperature of the body";
  SI.TemperatureSlope der_T(start=0) "Rate of change of the temperature (= der(T))";
  Modelica.Thermal.HeatTransfer.Interfaces.HeatPort_a port "Port of the body";
equation
  T = port.T;
  der_T = der(T);
  C*der(T) = port.Q_flow;
end HeatCapacitor;
