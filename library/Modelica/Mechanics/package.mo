within Modelica;
package Mechanics "One-dimensional mechanical systems"
  extends Modelica.Icons.Package;

  annotation(Documentation(info="<html><p>Translational and rotational 1D mechanics.</p></html>"));
end Mechanics;
