within Modelica;
package Thermal "Thermal systems"
  extends Modelica.Icons.Package;

  annotation(Documentation(info="<html><p>Heat transfer by lumped elements.</p></html>"));
end Thermal;
