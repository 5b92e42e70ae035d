within NavalArchitecture.Subsystems;
model SolarToElectricalConcept2 "Six high-efficiency panels (Concept 2) wired straight to the motor"
  extends SolarToElectrical(redeclare replaceable Components.SolarPanels.Mono215Panel panel);
end SolarToElectricalConcept2;
