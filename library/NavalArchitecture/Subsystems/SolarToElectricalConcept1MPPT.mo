within NavalArchitecture.Subsystems;
model SolarToElectricalConcept1MPPT "Six mid-range panels (Concept 1) behind an MPPT converter"
  extends SolarToElectricalMPPT(redeclare replaceable Components.SolarPanels.Poly125Panel panel);
end SolarToElectricalConcept1MPPT;
