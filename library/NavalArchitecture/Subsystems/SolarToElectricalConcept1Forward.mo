within NavalArchitecture.Subsystems;
model SolarToElectricalConcept1Forward "Concept 1's panels on the forward half of the deck (a panel distribution variant)"
  extends SolarToElectrical(redeclare replaceable Components.SolarPanels.Poly125Panel panel,
    x_panels = linspace(0.1, 0.9, nPanels));
end SolarToElectricalConcept1Forward;
