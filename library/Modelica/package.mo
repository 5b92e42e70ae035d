package Modelica "Modelica Standard Library: starter subset written for pymodelica_lite (MSL 4 class paths)"
  // No "extends Modelica.Icons.Package" here (unlike MSL): it would make the lookup of the
  // top package depend on one of its own children.

  annotation(version="4.0.0",
    Documentation(info="<html><p>A small, independently written subset of the Modelica Standard Library 4.
It keeps the MSL class paths, connector names and variable names, so that simulation results can be
compared with the MSL reference results signal by signal. Only the classes needed by a handful of
examples (translational and rotational mechanics, simple heat transfer, analog circuits) are present.</p></html>"));
end Modelica;
