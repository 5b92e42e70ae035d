within NavalArchitecture.Components;
package Overhead "Overhead: mass and cost of what is not modelled otherwise (deck, electronics, margin)"
  extends Modelica.Icons.VariantsPackage;

  package Records "Overhead data"
    extends Modelica.Icons.Package;

    partial record OverheadData "Mass and cost only"
      extends Interfaces.ComponentData;
    end OverheadData;

    record DeckAndElectronics "Panel deck frame, wiring, controller and margin"
      extends OverheadData(m = 12.3, length = 2, width = 1, height = 0.05, cost = 250,
        source = "Chosen: aluminium deck frame for 2 m2 of panels (10 kg), electronics and wiring (2.3 kg)");
    end DeckAndElectronics;

    record Payload5kg "A 5 kg payload"
      extends OverheadData(m = 5, length = 0.3, width = 0.2, height = 0.2, cost = 0,
        source = "A payload");
    end Payload5kg;
  end Records;

  partial model PartialOverhead "A mass on the frame, nothing else"
    replaceable parameter Records.OverheadData data "Overhead data" constrainedby Records.OverheadData;
    extends Interfaces.PartialMassOnFrame(m_body = data.m, r = {0, 0.4});
    annotation(__pml_shape(x = frame_a.x, y = frame_a.y, phi = frame_a.phi,
      graphics = {Rectangle(extent = {{r[1] - data.length/2, r[2] - data.height/2}, {r[1] + data.length/2, r[2] + data.height/2}},
        fillColor = {160, 120, 70}, lineColor = {60, 60, 60})}));
  end PartialOverhead;

  model DeckAndElectronicsOverhead "Deck, wiring and electronics"
    extends PartialOverhead(redeclare replaceable Records.DeckAndElectronics data);
  end DeckAndElectronicsOverhead;

  model Payload5kgOverhead "5 kg payload"
    extends PartialOverhead(redeclare replaceable Records.Payload5kg data);
  end Payload5kgOverhead;
end Overhead;
