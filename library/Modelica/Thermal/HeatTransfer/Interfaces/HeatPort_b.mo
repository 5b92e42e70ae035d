within Modelica.Thermal.HeatTransfer.Interfaces;
connector HeatPort_b "Thermal port (drawn hollow; used at the b side of elements)"
  extends HeatPort;
end HeatPort_b;
