within Modelica.Mechanics.Rotational;
package Sources "Rotational drives: prescribed torque or acceleration"
  extends Modelica.Icons.SourcesPackage;
end Sources;
