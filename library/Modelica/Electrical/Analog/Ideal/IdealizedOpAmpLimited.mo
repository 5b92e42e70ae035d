within Modelica.Electrical.Analog.Ideal;
model IdealizedOpAmpLimited "Operational amplifier with finite gain V0 whose output is clipped to the supply voltages"
  parameter Real V0 = 15000.0 "No-load amplification (output voltage per input voltage)";
  parameter Boolean useSupply = false "If true, the supply pins exist; else the supply voltages are Vps and Vns"
    annotation(Evaluate=true, HideResult=true);
  parameter SI.Voltage Vps = +15 "Positive supply voltage (used when useSupply = false)";
  parameter SI.Voltage Vns = -15 "Negative supply voltage (used when useSupply = false)";
  parameter Boolean strict = true "If true, the clipping is evaluated without events (noEvent)";
  parameter Modelica.Blocks.Types.LimiterHomotopy homotopyType = Modelica.Blocks.Types.LimiterHomotopy.NoHomotopy
    "Simplified model offered to homotopy-based initialization";
  SI.Voltage vps "Positive supply voltage";
  SI.Voltage vns "Negative supply voltage";
  SI.Voltage v_in = in_p.v - in_n.v "Input voltage difference";
  SI.Voltage v_out = out.v "Output voltage to ground";
  SI.Power p_in = in_p.v*in_p.i + in_n.v*in_n.i "Power taken in at the inputs";
  SI.Power p_out = out.v*out.i "Power taken in at the output";
  SI.Power p_s = -(p_in + p_out) "Power taken from the supply (the amplifier stores and dissipates nothing)";
  SI.Current i_s = p_s/(vps - vns) "Supply current";
  Modelica.Electrical.Analog.Interfaces.PositivePin in_p "Non-inverting input";
  Modelica.Electrical.Analog.Interfaces.NegativePin in_n "Inverting input";
  Modelica.Electrical.Analog.Interfaces.PositivePin out "Output";
  Modelica.Electrical.Analog.Interfaces.PositivePin s_p(final i=+i_s, final v=vps) if useSupply
    "Optional positive supply pin";
  Modelica.Electrical.Analog.Interfaces.NegativePin s_n(final i=-i_s, final v=vns) if useSupply
    "Optional negative supply pin";
protected
  SI.Voltage simplifiedExpr "Output voltage of the simplified model for homotopy";
equation
  if not useSupply then
    vps = Vps;
    vns = Vns;
  end if;
  // ideal inputs: no input current
  in_p.i = 0;
  in_n.i = 0;
  // the simplified characteristic homotopy may start from
  simplifiedExpr = (if homotopyType == Modelica.Blocks.Types.LimiterHomotopy.Linear then V0*v_in
    elseif homotopyType == Modelica.Blocks.Types.LimiterHomotopy.UpperLimit then vps
    elseif homotopyType == Modelica.Blocks.Types.LimiterHomotopy.LowerLimit then vns
    else 0);
  // output: amplified input voltage, clipped to [vns, vps] (continuous, kink at the limits)
  if strict then
    if homotopyType == Modelica.Blocks.Types.LimiterHomotopy.NoHomotopy then
      v_out = smooth(0, noEvent(if V0*v_in > vps then vps elseif V0*v_in < vns then vns else V0*v_in));
    else
      v_out = homotopy(actual=smooth(0, noEvent(if V0*v_in > vps then vps elseif V0*v_in < vns then vns
        else V0*v_in)), simplified=simplifiedExpr);
    end if;
  else
    if homotopyType == Modelica.Blocks.Types.LimiterHomotopy.NoHomotopy then
      v_out = smooth(0, if V0*v_in > vps then vps elseif V0*v_in < vns then vns else V0*v_in);
    else
      v_out = homotopy(actual=smooth(0, if V0*v_in > vps then vps elseif V0*v_in < vns then vns
        else V0*v_in), simplified=simplifiedExpr);
    end if;
  end if;
end IdealizedOpAmpLimited;
