within Modelica.Electrical.Analog;
package Semiconductors "Semiconductor devices (diode)"
  extends Modelica.Icons.Package;
  import Modelica.Constants.k "Boltzmann constant";
  import Modelica.Constants.q "Elementary charge";

protected
  function pow "x^y, as a function so that its derivative is found in one place"
    extends Modelica.Icons.Function;
    input Real x "Base";
    input Real y "Exponent";
    output Real z "x^y";
  algorithm
    z := x^y;
  end pow;

  function exlin "exp(x), continued by its tangent for x > Maxexp to avoid overflow"
    extends Modelica.Icons.Function;
    input Real x "Argument";
    input Real Maxexp "Argument from which on the tangent is used";
    output Real z "exp(x) up to Maxexp, the tangent line at Maxexp beyond";
  algorithm
    // exp(Maxexp)*(1 + (x - Maxexp)) is the tangent of exp at Maxexp
    z := if x > Maxexp then exp(Maxexp)*(1 + x - Maxexp) else exp(x);
  end exlin;

  annotation(Documentation(info="<html><p>Semiconductor devices. The exponential laws are
continued linearly above a maximal exponent so that large voltages do not overflow.</p></html>"));
end Semiconductors;
