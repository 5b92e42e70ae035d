within Modelica.Thermal.HeatTransfer;
package Sources "Prescribed temperatures and heat flows"
  extends Modelica.Icons.SourcesPackage;
end Sources;
