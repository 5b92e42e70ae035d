within Modelica.Thermal.HeatTransfer.Components;
model ThermalResistor "Linear heat conduction given by the thermal resistance (dT = R*Q_flow)"
  extends Modelica.Thermal.HeatTransfer.Interfaces.Element1D;
  parameter SI.ThermalResistance R "Thermal resistance (e.g. L/(lambda*A) for a slab)";
equation
  dT = R*Q_flow;
end ThermalResistor;
