within Modelica.Electrical.Analog.Interfaces;
connector PositivePin "Electrical pin on the positive side of a component (same variables as Pin)"
  SI.ElectricPotential v "Electric potential of the pin";
  flow SI.Current i "Current into the component through the pin";
end PositivePin;
