within Modelica.Mechanics;
package MultiBody "Three-dimensional mechanics: here only the types that the planar library shares with it"
  extends Modelica.Icons.Package;

  annotation(Documentation(info="<html><p>The bundled subset holds only <code>Types</code>: the
enumerations with which sensors and force elements (of PlanarMechanics too) choose the frame a
vector is resolved in. Bodies, joints and frames of the three-dimensional library are not
part of the subset.</p></html>"));
end MultiBody;
