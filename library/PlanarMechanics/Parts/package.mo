within PlanarMechanics;
package Parts "Rigid parts: bodies, fixed frames, rigid translations and rotations, springs and dampers"
  extends Modelica.Icons.Package;
end Parts;
