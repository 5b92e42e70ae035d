within Modelica.Thermal.HeatTransfer.Interfaces;
partial connector HeatPort "Thermal port (common base of heat port connectors)"
  SI.Temperature T "Temperature at the port";
  flow SI.HeatFlowRate Q_flow "Heat flow rate, positive when flowing into the component";
end HeatPort;
