within NavalArchitecture.Components;
package SolarPanels "Photovoltaic panels: single-diode model (Esram 2010) with irradiance input, area, mass and cost"
  extends Modelica.Icons.VariantsPackage;

  package Records "Panel data: a partial record and datasheet-like complete records"
    extends Modelica.Icons.Package;

    partial record PanelData "Parameters of a PV panel (single-diode model at standard test conditions)"
      extends Interfaces.ComponentData;
      parameter SI.Area A "Area of the panel";
      parameter SI.Efficiency eta_ref "Efficiency at the maximum power point at STC (Pmp/(G_ref A))";
      parameter SI.Current Isc "Short-circuit current at STC";
      parameter SI.Voltage Voc "Open-circuit voltage at STC";
      parameter SI.Voltage Vmp "Voltage at the maximum power point at STC";
      parameter SI.Current Imp "Current at the maximum power point at STC";
      parameter Integer Ns "Number of cells in series";
      parameter Real nIdeal(unit="1") "Diode ideality factor";
      parameter SI.Resistance Rs "Series resistance of the panel";
      parameter SI.Resistance Rsh "Shunt resistance of the panel";
      parameter SI.Temperature T_ref = 298.15 "Cell temperature at STC (the model keeps the cells at it)";
      parameter SI.HeatFlux G_ref = 1000 "Irradiance at STC";
    end PanelData;

    record Poly125 "Mid-range panel of the paper's Concept 1: 12.5 %, 0.333 m2, 0.54 kg (about 41.6 W at STC)"
      extends PanelData(m = 0.54, length = 0.666, width = 0.5, height = 0.02, cost = 60,
        A = 0.333, eta_ref = 0.125, Isc = 2.58, Voc = 21.6, Vmp = 17.4, Imp = 2.39, Ns = 36,
        nIdeal = 1.3, Rs = 0.40369932686, Rsh = 1064.41520524,
        source = "Efficiency, area, mass: the paper's Table 2 (Concept 1, per panel). Isc, Voc, Vmp, Imp: chosen like a 36-cell polycrystalline 40 W datasheet with Vmp*Imp/(1000 A) = 12.5 %. Rs, Rsh: fitted (ideality 1.3) so that the curve passes through Isc, Voc and (Vmp, Imp) with dP/dV = 0 there (tests/unit/naval/test_components.py checks it).");
    end Poly125;

    record Mono215 "High-efficiency panel of the paper's Concept 2: 21.5 %, 0.297 m2, 0.90 kg (about 63.8 W at STC)"
      extends PanelData(m = 0.90, length = 0.594, width = 0.5, height = 0.02, cost = 150,
        A = 0.297, eta_ref = 0.215, Isc = 3.62, Voc = 21.8, Vmp = 18.6, Imp = 3.43, Ns = 32,
        nIdeal = 1.1, Rs = 0.12795563156, Rsh = 920.64807203,
        source = "Efficiency, area, mass: the paper's Table 2 (Concept 2, per panel). Isc, Voc, Vmp, Imp: chosen like a 32-cell back-contact monocrystalline 64 W datasheet with Vmp*Imp/(1000 A) = 21.5 %. Rs, Rsh: fitted (ideality 1.1) through Isc, Voc and the MPP.");
    end Mono215;
  end Records;

  partial model PartialPanel "PV panel: single-diode equivalent circuit driven by the irradiance input, with its body on the frame"
    replaceable parameter Records.PanelData data "Panel data" constrainedby Records.PanelData;
    extends Interfaces.PartialMassOnFrame(m_body = data.m);
    extends Modelica.Electrical.Analog.Interfaces.OnePort(v(start = data.Voc), i(start = 0));
    Modelica.Blocks.Interfaces.RealInput G(unit = "W/m2") "Irradiance on the panel";
    Modelica.Blocks.Interfaces.RealOutput dIdV(unit = "S") "Differential conductance dI/dV of the delivered current (for a tracking converter)";
    SI.Current I "Current delivered by the panel (out of p, = -i)";
    SI.Current Iph "Photo-current";
    SI.Power P_solar "Solar power incident on the panel";
    SI.Power P_el "Electrical power delivered";
    final parameter SI.Voltage a = data.Ns*data.nIdeal*Modelica.Constants.k*data.T_ref/Modelica.Constants.q
      "Modified thermal voltage of the series cells, Ns n k T/q";
    final parameter SI.Current I0 = (data.Isc*(1 + data.Rs/data.Rsh) - data.Voc/data.Rsh)/(exp(data.Voc/a) - exp(data.Isc*data.Rs/a))
      "Diode saturation current: the curve passes through (0, Isc) and (Voc, 0) at STC";
    final parameter SI.Current Iph_ref = I0*(exp(data.Voc/a) - 1) + data.Voc/data.Rsh
      "Photo-current at STC";
  protected
    Real g_d(unit = "S") "Diode conductance at the operating point";
  equation
    I = -i;
    // photo-current proportional to the irradiance (cells held at T_ref)
    Iph = Iph_ref*G/data.G_ref;
    // single-diode equation: photo-current minus diode and shunt currents
    I = Iph - I0*(exp((v + I*data.Rs)/a) - 1) - (v + I*data.Rs)/data.Rsh;
    // its slope, from differentiating the single-diode equation at constant G
    g_d = I0/a*exp((v + I*data.Rs)/a);
    dIdV = -(g_d + 1/data.Rsh)/(1 + data.Rs*(g_d + 1/data.Rsh));
    P_solar = G*data.A;
    P_el = v*I;
    annotation(__pml_shape(x = frame_a.x, y = frame_a.y, phi = frame_a.phi,
      graphics = {Rectangle(extent = {{r[1] - data.length/2, r[2] - data.height/2}, {r[1] + data.length/2, r[2] + data.height/2}},
        fillColor = {20, 40, 120}, lineColor = {150, 170, 220})}));
  end PartialPanel;

  model Poly125Panel "Concept 1's mid-range panel"
    extends PartialPanel(redeclare replaceable Records.Poly125 data);
  end Poly125Panel;

  model Mono215Panel "Concept 2's high-efficiency panel"
    extends PartialPanel(redeclare replaceable Records.Mono215 data);
  end Mono215Panel;

  annotation(Documentation(info="<html><p>Single-diode PV model (after Esram 2010): the
photo-current is proportional to the irradiance input; the diode saturation current follows from
the record's Isc and Voc, so the curve at STC passes through both; Rs and Rsh are fitted so it
passes through the MPP too. Cell temperature is held at T_ref (no thermal model).</p></html>"));
end SolarPanels;
