within NavalArchitecture.Subsystems;
model SolarToElectricalConcept1 "Six mid-range panels (Concept 1) wired straight to the motor"
  extends SolarToElectrical(redeclare replaceable Components.SolarPanels.Poly125Panel panel);
end SolarToElectricalConcept1;
