within NavalArchitecture.Components;
package Converters "DC/DC converters: maximum-power-point tracking between the panels and the motor"
  extends Modelica.Icons.VariantsPackage;

  package Records "Converter data"
    extends Modelica.Icons.Package;

    partial record ConverterData "Parameters of a DC/DC converter"
      extends Interfaces.ComponentData;
      parameter SI.Efficiency eta "Power efficiency (output/input)";
    end ConverterData;

    record MPPT95 "Small MPPT charge-controller-class converter, 95 %"
      extends ConverterData(m = 0.3, length = 0.1, width = 0.07, height = 0.03, cost = 70,
        eta = 0.95, source = "Chosen: a 95 % efficient buck-boost MPPT converter");
    end MPPT95;
  end Records;

  partial model PartialMPPT "Ideal MPPT converter: holds its input at dP/dV = 0 of the source, passes eta times the power to the output"
    replaceable parameter Records.ConverterData data constrainedby Records.ConverterData "Converter data";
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
  equation
    p_in.i + n_in.i = 0;
    p_out.i + n_out.i = 0;
    v_in = p_in.v - n_in.v;
    v_out = p_out.v - n_out.v;
    i_in = p_in.i;
    i_out = -p_out.i;
    // tracking: at the source's maximum power point d(v i)/dv = i + v di/dv = 0
    i_in + v_in*dIdV_source = 0;
    // power transfer with the efficiency
    P_in = v_in*i_in;
    P_out = v_out*i_out;
    P_out = data.eta*P_in;
  end PartialMPPT;

  model MPPT95Converter "95 % MPPT converter"
    extends PartialMPPT(redeclare Records.MPPT95 data);
  end MPPT95Converter;
end Converters;
