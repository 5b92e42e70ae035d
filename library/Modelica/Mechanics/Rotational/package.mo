within Modelica.Mechanics;
package Rotational "One-dimensional rotational mechanics (inertias, gears, springs, dampers, torques)"
  extends Modelica.Icons.Package;
  import Modelica.Units.SI;

  annotation(Documentation(info="<html><p>Drive trains made of shafts that rotate about one axis.
A flange carries the absolute rotation angle <code>phi</code> of its cut and the cut torque
<code>tau</code>, counted positive when it acts on the component about the axis direction.</p></html>"));
end Rotational;
