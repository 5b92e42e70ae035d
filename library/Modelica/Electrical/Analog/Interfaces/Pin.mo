within Modelica.Electrical.Analog.Interfaces;
connector Pin "Electrical pin: potential and the current into the component"
  SI.ElectricPotential v "Electric potential of the pin";
  flow SI.Current i "Current into the component through the pin";
end Pin;
