within NavalArchitecture.Subsystems;
partial model SolarToElectricalMPPT "Solar panels in parallel behind a maximum-power-point-tracking converter"
  extends Interfaces.PartialEnergySource(final panel_efficiency = panel[1].data.eta_ref,
    final panel_area = panel[1].data.A, final panels_area = nPanels*panel[1].data.A,
    final panels_mass = sum(panel[k].data.m for k in 1:nPanels));
  parameter Integer nPanels = 6 "Number of panels (in parallel)";
  parameter SI.Position x_panels[nPanels] = linspace(-0.75, 0.75, nPanels) "Position of each panel along the deck";
  parameter SI.Position y_deck = 0.45 "Height of the deck above the keel";
  replaceable Components.SolarPanels.PartialPanel panel[nPanels]
    constrainedby Components.SolarPanels.PartialPanel(r = {{x_panels[k], y_deck} for k in 1:nPanels}) "The panels";
  replaceable Components.Converters.MPPT95Converter converter constrainedby Components.Converters.PartialMPPT "The tracker";
  Modelica.Electrical.Analog.Basic.Ground ground "Reference of the panels' side";
equation
  for k in 1:nPanels loop
    connect(panel[k].frame_a, frame_a);
    connect(panel[k].p, converter.p_in);
    connect(panel[k].n, converter.n_in);
    connect(irradiance, panel[k].G);
  end for;
  connect(converter.n_in, ground.p);
  connect(converter.frame_a, frame_a);
  connect(converter.p_out, p);
  connect(converter.n_out, n);
  // the parallel array's conductance is the sum of the panels'
  converter.dIdV_source = sum(panel[k].dIdV for k in 1:nPanels);
  P_source = sum(panel[k].P_solar for k in 1:nPanels);
end SolarToElectricalMPPT;
