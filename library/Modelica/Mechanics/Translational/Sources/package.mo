within Modelica.Mechanics.Translational;
package Sources "Translational drives: prescribed force or acceleration"
  extends Modelica.Icons.SourcesPackage;
end Sources;
