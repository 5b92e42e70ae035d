within Modelica;
package Blocks "Input/output blocks: sources, math, continuous, nonlinear and logical blocks"
  extends Modelica.Icons.Package;
  import Modelica.Units.SI;

  annotation(Documentation(info="<html><p>Causal blocks: connectors for Real, Boolean and Integer
signals, partial blocks, signal sources, static math blocks, linear continuous blocks with
their initialization choices (Types.Init), limiters and logical blocks.</p>
<p>Parameters that scale or offset a signal (gains, offsets, amplitudes, limits) are plain
Real: their unit is that of the signal, which the block does not know.</p></html>"));
end Blocks;
