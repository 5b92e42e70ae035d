within Modelica.Electrical.Analog;
package Ideal "Ideal elements: piecewise linear diodes and switches, nullor operational amplifiers"
  extends Modelica.Icons.Package;
end Ideal;
