within Modelica.Mechanics;
package Translational "One-dimensional translational mechanics (masses, springs, dampers, forces)"
  extends Modelica.Icons.Package;
  import Modelica.Units.SI;

  annotation(Documentation(info="<html><p>Components moving along one axis. A flange carries the
absolute position <code>s</code> of its cut and the cut force <code>f</code>, counted positive when
it acts on the component in the direction of the axis. Positions of all flanges are measured on the
same axis, so all components should be drawn with their axis pointing the same way.</p></html>"));
end Translational;
