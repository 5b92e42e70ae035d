within Modelica.Electrical;
package Analog "Analog electrical circuits: lumped elements connected at pins"
  extends Modelica.Icons.Package;

  annotation(Documentation(info="<html><p>Lumped analog circuits. A pin carries the electric
potential <code>v</code> and, as flow variable, the current <code>i</code> that flows into the
component through it; Kirchhoff's current law at a node is the flow sum of a connection set.</p></html>"));
end Analog;
