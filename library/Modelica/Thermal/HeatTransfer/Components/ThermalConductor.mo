within Modelica.Thermal.HeatTransfer.Components;
model ThermalConductor "Linear heat conduction (Q_flow = G*dT)"
  extends Modelica.Thermal.HeatTransfer.Interfaces.Element1D;
  parameter SI.ThermalConductance G "Thermal conductance (e.g. lambda*A/L for a slab)";
equation
  Q_flow = G*dT;
end ThermalConductor;
