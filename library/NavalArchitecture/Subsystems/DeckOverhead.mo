within NavalArchitecture.Subsystems;
model DeckOverhead "Deck frame, wiring and electronics"
  extends OverheadStructures(redeclare Components.Overhead.DeckAndElectronicsOverhead overhead);
end DeckOverhead;
