within Modelica.Blocks;
package Tables "Interpolation in tables of one and two abscissae"
  extends Modelica.Icons.Package;

  block CombiTable1Ds "Table look-up in one dimension, one input and several outputs (matrix or file)"
    extends Modelica.Blocks.Interfaces.SIMO(final nout = size(columns, 1));
    parameter Boolean tableOnFile = false "= true: the table is read from fileName";
    parameter Real table[:, :] = fill(0.0, 0, 2) "Abscissa u in the first column, the values in the others";
    parameter String tableName = "NoName" "Name of the table in the file";
    parameter String fileName = "NoName" "File of the table (text format #1, or CSV)";
    parameter String delimiter = "," "Column separator of a CSV file";
    parameter Integer nHeaderLines = 0 "Lines before the values in a CSV file";
    parameter Boolean verboseRead = true "Unused: pml prints nothing when it reads a file";
    parameter Integer columns[:] = 2:size(table, 2) "The columns of the table that are outputs";
    parameter Modelica.Blocks.Types.Smoothness smoothness = Modelica.Blocks.Types.Smoothness.LinearSegments
      "How the table is interpolated";
    parameter Modelica.Blocks.Types.Extrapolation extrapolation = Modelica.Blocks.Types.Extrapolation.LastTwoPoints
      "How the table is continued outside [u_min, u_max]";
    parameter Boolean verboseExtrapolation = false "Unused: pml gives no extrapolation warnings";
    final parameter Real u_min = Internal.getTable1DAbscissaUmin(tableID) "Smallest abscissa of the table";
    final parameter Real u_max = Internal.getTable1DAbscissaUmax(tableID) "Largest abscissa of the table";
  protected
    parameter Modelica.Blocks.Types.ExternalCombiTable1D tableID = Modelica.Blocks.Types.ExternalCombiTable1D(
      if tableOnFile then tableName else "NoName", if tableOnFile then fileName else "NoName",
      table, columns, smoothness, extrapolation, verboseRead, delimiter, nHeaderLines)
      "The table, built before the run";
  equation
    // output i interpolates the i-th selected column at u
    for i in 1:nout loop
      y[i] = Internal.getTable1DValue(tableID, i, u);
    end for;
    annotation(Documentation(info="<html><p>The outputs interpolate the columns
<code>columns</code> of the table at the input u (the abscissa is the first column), by
<code>smoothness</code> (linear or constant segments, Akima, modified Akima, Fritsch-Butland or
Steffen splines), continued outside the table by <code>extrapolation</code>. A repeated abscissa is
a jump (linear and constant segments only). With <code>tableOnFile</code>, the table
<code>tableName</code> is read from <code>fileName</code> (the text format: a first line
<code>#1</code>, then <code>double name(rows, columns)</code> and the numbers row by row; or CSV).
The table is fixed before the run.</p></html>"));
  end CombiTable1Ds;

  block CombiTable1Dv "Table look-up in one dimension, one input per output (matrix or file)"
    extends Modelica.Blocks.Interfaces.MIMOs(final n = size(columns, 1));
    parameter Boolean tableOnFile = false "= true: the table is read from fileName";
    parameter Real table[:, :] = fill(0.0, 0, 2) "Abscissa in the first column, the values in the others";
    parameter String tableName = "NoName" "Name of the table in the file";
    parameter String fileName = "NoName" "File of the table (text format #1, or CSV)";
    parameter String delimiter = "," "Column separator of a CSV file";
    parameter Integer nHeaderLines = 0 "Lines before the values in a CSV file";
    parameter Boolean verboseRead = true "Unused: pml prints nothing when it reads a file";
    parameter Integer columns[:] = 2:size(table, 2) "The columns of the table that are outputs";
    parameter Modelica.Blocks.Types.Smoothness smoothness = Modelica.Blocks.Types.Smoothness.LinearSegments
      "How the table is interpolated";
    parameter Modelica.Blocks.Types.Extrapolation extrapolation = Modelica.Blocks.Types.Extrapolation.LastTwoPoints
      "How the table is continued outside [u_min, u_max]";
    parameter Boolean verboseExtrapolation = false "Unused: pml gives no extrapolation warnings";
    final parameter Real u_min = Internal.getTable1DAbscissaUmin(tableID) "Smallest abscissa of the table";
    final parameter Real u_max = Internal.getTable1DAbscissaUmax(tableID) "Largest abscissa of the table";
  protected
    parameter Modelica.Blocks.Types.ExternalCombiTable1D tableID = Modelica.Blocks.Types.ExternalCombiTable1D(
      if tableOnFile then tableName else "NoName", if tableOnFile then fileName else "NoName",
      table, columns, smoothness, extrapolation, verboseRead, delimiter, nHeaderLines)
      "The table, built before the run";
  equation
    // output i interpolates the i-th selected column at input i
    for i in 1:n loop
      y[i] = Internal.getTable1DValue(tableID, i, u[i]);
    end for;
  end CombiTable1Dv;

  block CombiTable2Ds "Table look-up in two dimensions (matrix or file)"
    extends Modelica.Blocks.Interfaces.SI2SO;
    parameter Boolean tableOnFile = false "= true: the table is read from fileName";
    parameter Real table[:, :] = fill(0.0, 0, 2)
      "u1 down the first column, u2 along the first row, y inside (table[1, 1] is unused)";
    parameter String tableName = "NoName" "Name of the table in the file";
    parameter String fileName = "NoName" "File of the table (text format #1, or CSV)";
    parameter String delimiter = "," "Column separator of a CSV file";
    parameter Integer nHeaderLines = 0 "Lines before the values in a CSV file";
    parameter Boolean verboseRead = true "Unused: pml prints nothing when it reads a file";
    parameter Modelica.Blocks.Types.Smoothness smoothness = Modelica.Blocks.Types.Smoothness.LinearSegments
      "How the table is interpolated (pml: LinearSegments or ConstantSegments)";
    parameter Modelica.Blocks.Types.Extrapolation extrapolation = Modelica.Blocks.Types.Extrapolation.LastTwoPoints
      "How the table is continued outside its grid";
    parameter Boolean verboseExtrapolation = false "Unused: pml gives no extrapolation warnings";
    final parameter Real u_min[2] = Internal.getTable2DAbscissaUmin(tableID) "Smallest abscissae of the table";
    final parameter Real u_max[2] = Internal.getTable2DAbscissaUmax(tableID) "Largest abscissae of the table";
  protected
    parameter Modelica.Blocks.Types.ExternalCombiTable2D tableID = Modelica.Blocks.Types.ExternalCombiTable2D(
      if tableOnFile then tableName else "NoName", if tableOnFile then fileName else "NoName",
      table, smoothness, extrapolation, verboseRead, delimiter, nHeaderLines)
      "The table, built before the run";
  equation
    y = Internal.getTable2DValue(tableID, u1, u2);
  end CombiTable2Ds;

  package Internal "The functions of the external table objects"
    extends Modelica.Icons.Package;

    pure function getTable1DValue "Value of column icol of a 1-D table at u"
      input Modelica.Blocks.Types.ExternalCombiTable1D tableID;
      input Integer icol "Index among the selected columns";
      input Real u;
      output Real y;
    external "C" y = ModelicaStandardTables_CombiTable1D_getValue(tableID, icol, u);
    end getTable1DValue;

    pure function getTable1DAbscissaUmin "Smallest abscissa of a 1-D table"
      input Modelica.Blocks.Types.ExternalCombiTable1D tableID;
      output Real uMin;
    external "C" uMin = ModelicaStandardTables_CombiTable1D_minimumAbscissa(tableID);
    end getTable1DAbscissaUmin;

    pure function getTable1DAbscissaUmax "Largest abscissa of a 1-D table"
      input Modelica.Blocks.Types.ExternalCombiTable1D tableID;
      output Real uMax;
    external "C" uMax = ModelicaStandardTables_CombiTable1D_maximumAbscissa(tableID);
    end getTable1DAbscissaUmax;

    pure function getTimeTableValue "Value of column icol of a time table at (scaled) time"
      input Modelica.Blocks.Types.ExternalCombiTimeTable tableID;
      input Integer icol "Index among the selected columns";
      input Real timeIn "Scaled time";
      input Real nextTimeEvent "The next time event (scaled): the interval ending there is used";
      input Real pre_nextTimeEvent "Its value before the current event";
      output Real y;
    external "C" y = ModelicaStandardTables_CombiTimeTable_getValue(tableID, icol, timeIn,
        nextTimeEvent, pre_nextTimeEvent);
    end getTimeTableValue;

    pure function getTimeTableTmin "First time of a time table (scaled)"
      input Modelica.Blocks.Types.ExternalCombiTimeTable tableID;
      output Real timeMin;
    external "C" timeMin = ModelicaStandardTables_CombiTimeTable_minimumTime(tableID);
    end getTimeTableTmin;

    pure function getTimeTableTmax "Last time of a time table (scaled)"
      input Modelica.Blocks.Types.ExternalCombiTimeTable tableID;
      output Real timeMax;
    external "C" timeMax = ModelicaStandardTables_CombiTimeTable_maximumTime(tableID);
    end getTimeTableTmax;

    pure function getNextTimeEvent "The next time event of a time table after timeIn (scaled)"
      input Modelica.Blocks.Types.ExternalCombiTimeTable tableID;
      input Real timeIn "Scaled time";
      output Real nextTimeEvent "Scaled; the largest Real when there is none";
    external "C" nextTimeEvent = ModelicaStandardTables_CombiTimeTable_nextTimeEvent(tableID, timeIn);
    end getNextTimeEvent;

    pure function getTable2DValue "Value of a 2-D table at (u1, u2)"
      input Modelica.Blocks.Types.ExternalCombiTable2D tableID;
      input Real u1;
      input Real u2;
      output Real y;
    external "C" y = ModelicaStandardTables_CombiTable2D_getValue(tableID, u1, u2);
    end getTable2DValue;

    pure function getTable2DAbscissaUmin "Smallest abscissae of a 2-D table"
      input Modelica.Blocks.Types.ExternalCombiTable2D tableID;
      output Real uMin[2];
    external "C" ModelicaStandardTables_CombiTable2D_minimumAbscissa(tableID, uMin);
    end getTable2DAbscissaUmin;

    pure function getTable2DAbscissaUmax "Largest abscissae of a 2-D table"
      input Modelica.Blocks.Types.ExternalCombiTable2D tableID;
      output Real uMax[2];
    external "C" ModelicaStandardTables_CombiTable2D_maximumAbscissa(tableID, uMax);
    end getTable2DAbscissaUmax;
  end Internal;

  annotation(Documentation(info="<html><p>Tables of one abscissa (CombiTable1Ds, CombiTable1Dv)
and of two (CombiTable2Ds), given as a matrix or read from a file, with the parameters of the
Modelica Standard Library's blocks of the same names. The tables are external objects
(<code>ExternalObject</code>, spec 12.9.7) that pml builds before the run
(pymodelica_lite/externals/tables.py).</p></html>"));
end Tables;
