within Modelica;
package Electrical "Electrical systems (analog circuits)"
  extends Modelica.Icons.Package;
  import Modelica.Units.SI;

  annotation(Documentation(info="<html><p>Electrical components. Only the analog library
(<code>Analog</code>) is present in this subset.</p></html>"));
end Electrical;
