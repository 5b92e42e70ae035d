within NavalArchitecture.Subsystems;
model DeckOverhead "Deck frame, wiring and electronics"
  extends OverheadStructures(redeclare replaceable Components.Overhead.DeckAndElectronicsOverhead overhead);
end DeckOverhead;
