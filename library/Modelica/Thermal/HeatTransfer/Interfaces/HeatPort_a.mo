within Modelica.Thermal.HeatTransfer.Interfaces;
connector HeatPort_a "Thermal port (drawn filled; used at the a side of elements)"
  extends HeatPort;
end HeatPort_a;
