within Modelica.Blocks;
package Types "Enumerations used as parameter types by the blocks"
  extends Modelica.Icons.TypesPackage;

  type Init = enumeration(
      NoInit "No initial equations: start values are guesses",
      SteadyState "The state derivatives are zero at the start",
      InitialState "The states start at their start parameters",
      InitialOutput "The output starts at y_start (the other states in steady state where possible)")
    "How a block with states is initialized" annotation(Evaluate=true);

  type SimpleController = enumeration(
      P "Proportional only",
      PI "Proportional and integral",
      PD "Proportional and derivative",
      PID "Proportional, integral and derivative")
    "Which parts a simple controller has" annotation(Evaluate=true);

  type LimiterHomotopy = enumeration(
      NoHomotopy "The limited expression is used during initialization too",
      Linear "During homotopy initialization, the output equals the input",
      UpperLimit "During homotopy initialization, the output is held at the upper limit",
      LowerLimit "During homotopy initialization, the output is held at the lower limit")
    "Which simplified model a limiter offers to homotopy-based initialization" annotation(Evaluate=true);

  type Smoothness = enumeration(
      LinearSegments "Linear interpolation between the table points",
      ContinuousDerivative "Akima spline through the table points (continuous derivative)",
      ConstantSegments "Value of the table point at the left end of the segment",
      MonotoneContinuousDerivative1 "Fritsch-Butland spline (monotone where the data are, continuous derivative)",
      MonotoneContinuousDerivative2 "Steffen spline (monotone where the data are, continuous derivative)",
      ModifiedContinuousDerivative "Modified Akima spline (no overshoot on flat parts)")
    "How a table is interpolated between its points" annotation(Evaluate=true);

  type Extrapolation = enumeration(
      HoldLastPoint "Outside the table: the first or last value",
      LastTwoPoints "Outside the table: the line with the slope at the first or last point",
      Periodic "The table repeated with period u_max - u_min",
      NoExtrapolation "Outside the table is an error")
    "How a table is continued beyond its first and last points" annotation(Evaluate=true);

  type TimeEvents = enumeration(
      Always "A time event at every time point of the table",
      AtDiscontinuities "Time events at the jumps only (a time point given twice)",
      NoTimeEvents "No time events at the table's time points")
    "Where a time table makes time events" annotation(Evaluate=true);

  class ExternalCombiTimeTable "A time table held by the simulator (spec 12.9.7)"
    extends ExternalObject;

    function constructor "Build the time table: the first column is time"
      input String tableName "Name of the table in the file (\"NoName\": from table)";
      input String fileName "File of the table (\"NoName\": from table)";
      input Real table[:, :] "Time in the first column, values in the others";
      input Real startTime "Before it (scaled time) the values are 0";
      input Integer columns[:] "The columns that are outputs";
      input Modelica.Blocks.Types.Smoothness smoothness;
      input Modelica.Blocks.Types.Extrapolation extrapolation;
      input Real shiftTime = 0 "Scaled time at which the table's time axis starts";
      input Modelica.Blocks.Types.TimeEvents timeEvents = Modelica.Blocks.Types.TimeEvents.Always;
      input Boolean verboseRead = true "Unused: pml prints nothing when it reads a file";
      input String delimiter = "," "Column separator of a CSV file";
      input Integer nHeaderLines = 0 "Lines before the values in a CSV file";
      output ExternalCombiTimeTable externalCombiTimeTable;
    external "C" externalCombiTimeTable = ModelicaStandardTables_CombiTimeTable_init3(fileName,
        tableName, table, size(table, 1), size(table, 2), startTime, columns, size(columns, 1),
        smoothness, extrapolation, shiftTime, timeEvents, verboseRead, delimiter, nHeaderLines);
    end constructor;

    function destructor "Nothing to free: pml holds the table as data"
      input ExternalCombiTimeTable externalCombiTimeTable;
    external "C" ModelicaStandardTables_CombiTimeTable_close(externalCombiTimeTable);
    end destructor;
  end ExternalCombiTimeTable;

  class ExternalCombiTable1D "A table of one abscissa held by the simulator (spec 12.9.7)"
    extends ExternalObject;

    function constructor "Build the table: the abscissa is the first column"
      input String tableName "Name of the table in the file (\"NoName\": from table)";
      input String fileName "File of the table (\"NoName\": from table)";
      input Real table[:, :] "Abscissa in the first column, values in the others";
      input Integer columns[:] "The columns that are outputs";
      input Modelica.Blocks.Types.Smoothness smoothness;
      input Modelica.Blocks.Types.Extrapolation extrapolation = Modelica.Blocks.Types.Extrapolation.LastTwoPoints;
      input Boolean verboseRead = true "Unused: pml prints nothing when it reads a file";
      input String delimiter = "," "Column separator of a CSV file";
      input Integer nHeaderLines = 0 "Lines before the values in a CSV file";
      output ExternalCombiTable1D externalCombiTable1D;
    external "C" externalCombiTable1D = ModelicaStandardTables_CombiTable1D_init3(fileName,
        tableName, table, size(table, 1), size(table, 2), columns, size(columns, 1), smoothness,
        extrapolation, verboseRead, delimiter, nHeaderLines);
    end constructor;

    function destructor "Nothing to free: pml holds the table as data"
      input ExternalCombiTable1D externalCombiTable1D;
    external "C" ModelicaStandardTables_CombiTable1D_close(externalCombiTable1D);
    end destructor;
  end ExternalCombiTable1D;

  class ExternalCombiTable2D "A table of two abscissae held by the simulator (spec 12.9.7)"
    extends ExternalObject;

    function constructor "Build the table: u1 down the first column, u2 along the first row"
      input String tableName "Name of the table in the file (\"NoName\": from table)";
      input String fileName "File of the table (\"NoName\": from table)";
      input Real table[:, :] "Grids in the first column and row, values inside";
      input Modelica.Blocks.Types.Smoothness smoothness;
      input Modelica.Blocks.Types.Extrapolation extrapolation = Modelica.Blocks.Types.Extrapolation.LastTwoPoints;
      input Boolean verboseRead = true "Unused: pml prints nothing when it reads a file";
      input String delimiter = "," "Column separator of a CSV file";
      input Integer nHeaderLines = 0 "Lines before the values in a CSV file";
      output ExternalCombiTable2D externalCombiTable2D;
    external "C" externalCombiTable2D = ModelicaStandardTables_CombiTable2D_init3(fileName,
        tableName, table, size(table, 1), size(table, 2), smoothness, extrapolation,
        verboseRead, delimiter, nHeaderLines);
    end constructor;

    function destructor "Nothing to free: pml holds the table as data"
      input ExternalCombiTable2D externalCombiTable2D;
    external "C" ModelicaStandardTables_CombiTable2D_close(externalCombiTable2D);
    end destructor;
  end ExternalCombiTable2D;

  annotation(Documentation(info="<html><p>The enumerations are evaluated at translation time
(<code>Evaluate=true</code>): they select equations, not values.</p></html>"));
end Types;
