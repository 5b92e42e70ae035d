within NavalArchitecture.Components;
package Converters "DC/DC converters: maximum-power-point tracking between the panels and the motor"
  extends Modelica.Icons.VariantsPackage;

  package Records "Converter data"
    extends Modelica.Icons.Package;

    partial record ConverterData "Parameters of a DC/DC converter"
      extends Interfaces.ComponentData;
      parameter SI.Efficiency eta "Power efficiency (output/input)";
      parameter SI.Time tau_track "Time constant of the tracking loop";
      parameter SI.Current I_ref "Current scale of the tracking loop (about the source's short-circuit current)";
      parameter Real D_start(unit = "1") "Voltage conversion ratio v_out/v_in at the start";
    end ConverterData;

    record MPPT95 "Small MPPT charge-controller-class converter, 95 %"
      extends ConverterData(m = 0.3, length = 0.1, width = 0.07, height = 0.03, cost = 70,
        eta = 0.95, tau_track = 0.2, I_ref = 10, D_start = 0.3,
        source = "Chosen: a 95 % efficient buck-boost MPPT converter with a 0.2 s tracking loop");
    end MPPT95;
  end Records;

  partial model PartialMPPT "MPPT converter: a DC transformer v_out = D v_in passing eta times the power, D driven by a hill-climbing loop to dP/dV = 0"
    replaceable parameter Records.ConverterData data "Converter data" constrainedby Records.ConverterData;
    extends Interfaces.PartialMassOnFrame(m_body = data.m, r = {0, 0.3});
    Modelica.Electrical.Analog.Interfaces.PositivePin p_in "Input from the panels (+)";
    Modelica.Electrical.Analog.Interfaces.NegativePin n_in "Input from the panels (-)";
    Modelica.Electrical.Analog.Interfaces.PositivePin p_out "Output to the load (+)";
    Modelica.Electrical.Analog.Interfaces.NegativePin n_out "Output to the load (-)";
    Modelica.Blocks.Interfaces.RealInput dIdV_source(unit = "S") "Differential conductance of the source (what a tracker measures by perturbation)";
    SI.Voltage v_in "Input voltage";
    SI.Current i_in "Input current";
    SI.Voltage v_out "Output voltage";
    SI.Current i_out "Output current delivered";
    SI.Power P_in "Power taken from the source";
    SI.Power P_out "Power delivered";
    Real D(unit = "1") "Voltage conversion ratio v_out/v_in (the duty-cycle function of a buck-boost stage)";
    Real dPdV(unit = "A") "Slope of the source's power curve at the input, i + v di/dv";
  initial equation
    D = data.D_start;
  equation
    p_in.i + n_in.i = 0;
    p_out.i + n_out.i = 0;
    v_in = p_in.v - n_in.v;
    v_out = p_out.v - n_out.v;
    i_in = p_in.i;
    i_out = -p_out.i;
    // tracking: the loop moves D until the source's power curve is flat, d(v i)/dv = 0
    // (a positive slope means the input voltage may rise: lower D, i.e. load the source less)
    dPdV = i_in + v_in*dIdV_source;
    der(D) = -dPdV/(data.I_ref*data.tau_track);
    // a DC transformer: the output voltage is D times the input voltage
    v_out = D*v_in;
    // currents: eta i_in = D i_out, so that the output power is eta times the input power
    data.eta*i_in = D*i_out;
    P_in = v_in*i_in;
    P_out = v_out*i_out;
    annotation(__pml_shape(x = frame_a.x, y = frame_a.y, phi = frame_a.phi,
      graphics = {Rectangle(extent = {{r[1] - data.length/2, r[2] - data.height/2}, {r[1] + data.length/2, r[2] + data.height/2}},
        fillColor = {30, 130, 60}, lineColor = {60, 60, 60})}));
  end PartialMPPT;

  model MPPT95Converter "95 % MPPT converter"
    extends PartialMPPT(redeclare replaceable Records.MPPT95 data);
  end MPPT95Converter;
end Converters;
