within Modelica.Electrical.Analog;
package Sources "Ideal voltage and current sources"
  extends Modelica.Icons.SourcesPackage;
end Sources;
