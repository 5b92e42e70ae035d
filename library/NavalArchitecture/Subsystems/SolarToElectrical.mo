within NavalArchitecture.Subsystems;
partial model SolarToElectrical "Solar panels wired in parallel straight to the pins (the paper's subsystem); panels spread evenly along the deck"
  extends Interfaces.PartialEnergySource(final panel_efficiency = panel[1].data.eta_ref,
    final panel_area = panel[1].data.A, final panels_area = nPanels*panel[1].data.A,
    final panels_mass = sum(panel[k].data.m for k in 1:nPanels));
  parameter Integer nPanels = 6 "Number of panels (in parallel)";
  parameter SI.Position x_panels[nPanels] = linspace(-0.75, 0.75, nPanels) "Position of each panel along the deck (x, from the boat frame)";
  parameter SI.Position y_deck = 0.45 "Height of the deck above the keel";
  replaceable Components.SolarPanels.PartialPanel panel[nPanels]
    constrainedby Components.SolarPanels.PartialPanel(r = {{x_panels[k], y_deck} for k in 1:nPanels}) "The panels";
equation
  for k in 1:nPanels loop
    connect(panel[k].frame_a, frame_a);
    connect(panel[k].p, p);
    connect(panel[k].n, n);
    connect(irradiance, panel[k].G);
  end for;
  P_source = sum(panel[k].P_solar for k in 1:nPanels);
end SolarToElectrical;
