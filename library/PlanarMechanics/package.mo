within;
package PlanarMechanics "Planar (two-dimensional) mechanics: bodies, joints, forces and sensors in the x-y plane"
  extends Modelica.Icons.Package;
  import SI = Modelica.Units.SI;

  annotation(Documentation(info="<html><p>A planar multibody library named like the open
PlanarMechanics library (DLR) that complements the Modelica Standard Library, written for
pymodelica_lite from the physics. Every component moves in the x-y plane of the world frame.
A frame connector (<code>Interfaces.Frame</code>) carries the position <code>x</code>,
<code>y</code> and the rotation angle <code>phi</code> of a coordinate system (potentials,
resolved in the world frame) and the cut force <code>fx</code>, <code>fy</code> (resolved in
the world frame) and the cut torque <code>t</code> about the z axis (flows, positive when they
act on the component). Gravity comes from an <code>inner PlanarWorld planarWorld</code>.</p>
<p>Animation is not supported: the animation parameters of the world are kept so that models
written for the open library load, but no shape is computed.</p></html>"));
end PlanarMechanics;
