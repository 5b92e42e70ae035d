within Modelica.Electrical.Analog.Examples.OpAmps.OpAmpCircuits;
partial model PartialOpAmp "Four-pin circuit around one limited operational amplifier with constant supply"
  extends Modelica.Electrical.Analog.Interfaces.FourPin;
  parameter SI.Voltage Vps = +15 "Positive supply voltage";
  parameter SI.Voltage Vns = -15 "Negative supply voltage";
  parameter Real V0 = 15000.0 "No-load amplification";
  Modelica.Electrical.Analog.Ideal.IdealizedOpAmpLimited opAmp(V0=V0, final useSupply=false,
    final Vps=Vps, final Vns=Vns, out(i(start=0, fixed=false))) "Operational amplifier";
end PartialOpAmp;
