within Modelica.Thermal;
package HeatTransfer "Lumped thermal networks (heat capacitors, conductors, sources, sensors)"
  extends Modelica.Icons.Package;
  import Modelica.Units.SI;

  annotation(Documentation(info="<html><p>A heat port carries the temperature <code>T</code> of the
cut and the heat flow rate <code>Q_flow</code>, positive when heat flows into the component.</p></html>"));
end HeatTransfer;
