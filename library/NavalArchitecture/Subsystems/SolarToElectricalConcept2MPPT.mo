within NavalArchitecture.Subsystems;
model SolarToElectricalConcept2MPPT "Six high-efficiency panels (Concept 2) behind an MPPT converter"
  extends SolarToElectricalMPPT(redeclare replaceable Components.SolarPanels.Mono215Panel panel);
end SolarToElectricalConcept2MPPT;
