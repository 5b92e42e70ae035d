within Modelica;
package Blocks "Input/output blocks (signal sources and their interfaces)"
  extends Modelica.Icons.Package;
  import Modelica.Units.SI;

  annotation(Documentation(info="<html><p>Causal blocks: connectors for Real, Boolean and Integer
signals, partial blocks, and signal sources.</p></html>"));
end Blocks;
