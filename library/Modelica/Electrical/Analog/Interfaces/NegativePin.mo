within Modelica.Electrical.Analog.Interfaces;
connector NegativePin "Electrical pin on the negative side of a component (same variables as Pin)"
  SI.ElectricPotential v "Electric potential of the pin";
  flow SI.Current i "Current into the component through the pin";
end NegativePin;
