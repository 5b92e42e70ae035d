within PlanarMechanics;
package Joints "Joints with one degree of freedom between two frames"
  extends Modelica.Icons.Package;
end Joints;
