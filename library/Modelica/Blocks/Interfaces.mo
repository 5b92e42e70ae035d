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

  partial block partialBooleanSO "Block with one Boolean output"
    extends Modelica.Blocks.Icons.BooleanBlock;
    BooleanOutput y "Output signal";
  end partialBooleanSO;

  partial block partialBooleanSource "Boolean source"
    extends partialBooleanSO;
  end partialBooleanSource;

  partial block partialBooleanSISO "Block with one Boolean input and one Boolean output"
    extends Modelica.Blocks.Icons.BooleanBlock;
    BooleanInput u "Input signal";
    BooleanOutput y "Output signal";
  end partialBooleanSISO;

  annotation(Documentation(info="<html><p>Connectors are short classes of Real, Boolean or
Integer with an <code>input</code> or <code>output</code> prefix.</p></html>"));
end Interfaces;
