within Modelica.Mechanics.Translational;
package Components "Translational elements: fixed point, mass, rod, spring, damper"
  extends Modelica.Icons.Package;
end Components;
