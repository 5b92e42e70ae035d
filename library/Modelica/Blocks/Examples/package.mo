within Modelica.Blocks;
package Examples "Runnable models built from blocks"
  extends Modelica.Icons.ExamplesPackage;

  annotation(Documentation(info="<html><p>Examples under the MSL names, with the same components,
parameters and experiment settings, so that the MSL reference results apply to them.</p></html>"));
end Examples;
