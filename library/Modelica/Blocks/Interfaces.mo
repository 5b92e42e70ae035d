within Modelica.Blocks;
package Interfaces "Signal connectors and partial blocks"
  extends Modelica.Icons.InterfacesPackage;

  connector RealInput = input Real "Connector of a Real input signal";
  connector RealOutput = output Real "Connector of a Real output signal";
  connector BooleanInput = input Boolean "Connector of a Boolean input signal";
  connector BooleanOutput = output Boolean "Connector of a Boolean output signal";
  connector IntegerInput = input Integer "Connector of an Integer input signal";
  connector IntegerOutput = output Integer "Connector of an Integer output signal";

  partial block SO "Block with one Real output"
    extends Modelica.Blocks.Icons.Block;
    RealOutput y "Output signal";
  end SO;

  partial block MO "Block with a vector of Real outputs"
    extends Modelica.Blocks.Icons.Block;
    parameter Integer nout(min=1) = 1 "Number of outputs";
    RealOutput y[nout] "Output signals";
  end MO;

  partial block SISO "Block with one Real input and one Real output"
    extends Modelica.Blocks.Icons.Block;
    RealInput u "Input signal";
    RealOutput y "Output signal";
  end SISO;

  partial block SI2SO "Block with two Real inputs and one Real output"
    extends Modelica.Blocks.Icons.Block;
    RealInput u1 "First input signal";
    RealInput u2 "Second input signal";
    RealOutput y "Output signal";
  end SI2SO;

  partial block MISO "Block with a vector of Real inputs and one Real output"
    extends Modelica.Blocks.Icons.Block;
    parameter Integer nin = 1 "Number of inputs";
    RealInput u[nin] "Input signals";
    RealOutput y "Output signal";
  end MISO;

  partial block SVcontrol "Controller with a reference input and a measurement input"
    extends Modelica.Blocks.Icons.Block;
    RealInput u_s "Reference (set point) signal";
    RealInput u_m "Measured signal";
    RealOutput y "Actuator signal";
  end SVcontrol;

  partial block SignalSource "Real source with offset and start time"
    extends SO;
    parameter Real offset = 0 "Value of y before startTime (added to the signal afterwards)";
    parameter SI.Time startTime = 0 "Time at which the signal starts";
  end SignalSource;

  partial block SIMO "Block with one Real input and a vector of Real outputs"
    extends Modelica.Blocks.Icons.Block;
    parameter Integer nout = 1 "Number of outputs";
    RealInput u "Input signal";
    RealOutput y[nout] "Output signals";
  end SIMO;

  partial block MIMO "Block with a vector of Real inputs and a vector of Real outputs"
    extends Modelica.Blocks.Icons.Block;
    parameter Integer nin = 1 "Number of inputs";
    parameter Integer nout = 1 "Number of outputs";
    RealInput u[nin] "Input signals";
    RealOutput y[nout] "Output signals";
  end MIMO;

  partial block MIMOs "Block with as many Real outputs as Real inputs"
    extends Modelica.Blocks.Icons.Block;
    parameter Integer n = 1 "Number of inputs (and of outputs)";
    RealInput u[n] "Input signals";
    RealOutput y[n] "Output signals";
  end MIMOs;

  partial block partialBooleanSO "Block with one Boolean output"
    BooleanOutput y "Output signal";
    extends Modelica.Blocks.Icons.PartialBooleanBlock;
  end partialBooleanSO;

  partial block partialBooleanSource "Boolean source"
    extends Modelica.Blocks.Icons.PartialBooleanBlock;
    BooleanOutput y "Output signal";
  end partialBooleanSource;

  partial block partialBooleanSI "Block with one Boolean input"
    extends Modelica.Blocks.Icons.PartialBooleanBlock;
    BooleanInput u "Input signal";
  end partialBooleanSI;

  partial block partialBooleanSISO "Block with one Boolean input and one Boolean output"
    extends Modelica.Blocks.Icons.PartialBooleanBlock;
    BooleanInput u "Input signal";
    BooleanOutput y "Output signal";
  end partialBooleanSISO;

  partial block partialBooleanSI2SO "Block with two Boolean inputs and one Boolean output"
    extends Modelica.Blocks.Icons.PartialBooleanBlock;
    BooleanInput u1 "First input signal";
    BooleanInput u2 "Second input signal";
    BooleanOutput y "Output signal";
  end partialBooleanSI2SO;

  partial block partialBooleanThresholdComparison "Compares a Real input with a threshold"
    parameter Real threshold = 0 "Value the input is compared with";
    RealInput u "Input signal";
    BooleanOutput y "Result of the comparison";
    extends Modelica.Blocks.Icons.PartialBooleanBlock;
  end partialBooleanThresholdComparison;

  partial block partialBooleanComparison "Compares two Real inputs"
    RealInput u1 "First input signal";
    RealInput u2 "Second input signal";
    BooleanOutput y "Result of the comparison";
    extends Modelica.Blocks.Icons.PartialBooleanBlock;
  end partialBooleanComparison;

  annotation(Documentation(info="<html><p>Connectors are short classes of Real, Boolean or
Integer with an <code>input</code> or <code>output</code> prefix.</p></html>"));
end Interfaces;
