within PlanarMechanics;
package Sources "Forces and torques given by signals"
  extends Modelica.Icons.SourcesPackage;
end Sources;
