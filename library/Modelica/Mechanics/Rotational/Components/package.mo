within Modelica.Mechanics.Rotational;
package Components "Rotational elements: fixed flange, inertia, gear, spring, damper"
  extends Modelica.Icons.Package;
end Components;
