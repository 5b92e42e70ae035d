within Modelica.Thermal.HeatTransfer.Components;
model Convection "Convective heat transfer from a solid to a fluid; conductance Gc given as input"
  SI.HeatFlowRate Q_flow "Heat flow rate from solid to fluid";
  SI.TemperatureDifference dT "Temperature difference solid.T - fluid.T";
  Modelica.Blocks.Interfaces.RealInput Gc(unit="W/K") "Convective thermal conductance";
  Modelica.Thermal.HeatTransfer.Interfaces.HeatPort_a solid "Port at the wall";
  Modelica.Thermal.HeatTransfer.Interfaces.HeatPort_b fluid "Port at the fluid";
equation
  dT = solid.T - fluid.T;
  solid.Q_flow = Q_flow;
  fluid.Q_flow = -Q_flow;
  Q_flow = Gc*dT;
end Convection;
