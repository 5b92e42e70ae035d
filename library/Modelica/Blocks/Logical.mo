within Modelica.Blocks;
package Logical "Blocks with Boolean outputs: logic, comparisons, on-off controllers"
  extends Modelica.Icons.Package;

  block Not "Logical negation: y = not u"
    extends Blocks.Interfaces.partialBooleanSISO;
  equation
    y = not u;
  end Not;

  block And "Logical conjunction: y = u1 and u2"
    extends Blocks.Interfaces.partialBooleanSI2SO;
  equation
    y = u1 and u2;
  end And;

  block Or "Logical disjunction: y = u1 or u2"
    extends Blocks.Interfaces.partialBooleanSI2SO;
  equation
    y = u1 or u2;
  end Or;

  block GreaterThreshold "y = u > threshold"
    extends Blocks.Interfaces.partialBooleanThresholdComparison;
  equation
    y = u > threshold;
  end GreaterThreshold;

  block LessThreshold "y = u < threshold"
    extends Blocks.Interfaces.partialBooleanThresholdComparison;
  equation
    y = u < threshold;
  end LessThreshold;

  block Greater "y = u1 > u2"
    extends Blocks.Interfaces.partialBooleanComparison;
  equation
    y = u1 > u2;
  end Greater;

  block Less "y = u1 < u2"
    extends Blocks.Interfaces.partialBooleanComparison;
  equation
    y = u1 < u2;
  end Less;

  block Hysteresis "Switches on above uHigh and off below uLow, keeps its value in between"
    extends Modelica.Blocks.Icons.PartialBooleanBlock;
    parameter Real uLow(start=0) "Below this, y becomes false";
    parameter Real uHigh(start=1) "Above this, y becomes true";
    parameter Boolean pre_y_start = false "Value of pre(y) at the start";
    Blocks.Interfaces.RealInput u "Input signal";
    Blocks.Interfaces.BooleanOutput y "True once u exceeded uHigh, until it falls below uLow";
  initial equation
    pre(y) = pre_y_start;
  equation
    assert(uHigh > uLow, "Hysteresis: uHigh must be greater than uLow");
    // between the thresholds the previous value holds
    y = u > uHigh or pre(y) and u >= uLow;
  end Hysteresis;

  block OnOffController "On-off controller: true while u is below the band around reference"
    extends Modelica.Blocks.Icons.PartialBooleanBlock;
    Blocks.Interfaces.RealInput reference "Set point";
    Blocks.Interfaces.RealInput u "Measured signal";
    Blocks.Interfaces.BooleanOutput y "True to switch the actuator on";
    parameter Real bandwidth(start=0.1) "Width of the band around the reference in which y holds";
    parameter Boolean pre_y_start = false "Value of pre(y) at the start";
  initial equation
    pre(y) = pre_y_start;
  equation
    // on below reference - bandwidth/2, off above reference + bandwidth/2, unchanged in between
    y = pre(y) and (u < reference + bandwidth/2) or (u < reference - bandwidth/2);
  end OnOffController;

  block Switch "Output u1 while u2 is true, else u3"
    extends Modelica.Blocks.Icons.PartialBooleanBlock;
    Blocks.Interfaces.RealInput u1 "Output while u2 is true";
    Blocks.Interfaces.BooleanInput u2 "Selects u1 (true) or u3 (false)";
    Blocks.Interfaces.RealInput u3 "Output while u2 is false";
    Blocks.Interfaces.RealOutput y "Selected input";
  equation
    y = if u2 then u1 else u3;
  end Switch;

  annotation(Documentation(info="<html><p>Logical blocks.</p></html>"));
end Logical;
