within Modelica;
package Math "Elementary mathematical functions as Modelica functions"
  extends Modelica.Icons.Package;

  // Each wrapper forwards to the builtin function of the same name, reached through
  // a global name (leading dot) so that it does not find itself.

  function sin "Sine"
    extends Modelica.Icons.Function;
    input Modelica.Units.SI.Angle u "Angle";
    output Real y "sin(u)";
  algorithm
    y := .sin(u);
    annotation(Inline=true);
  end sin;

  function cos "Cosine"
    extends Modelica.Icons.Function;
    input Modelica.Units.SI.Angle u "Angle";
    output Real y "cos(u)";
  algorithm
    y := .cos(u);
    annotation(Inline=true);
  end cos;

  function tan "Tangent (u shall not be -pi/2, pi/2, 3*pi/2, ...)"
    extends Modelica.Icons.Function;
    input Modelica.Units.SI.Angle u "Angle";
    output Real y "tan(u)";
  algorithm
    y := .tan(u);
    annotation(Inline=true);
  end tan;

  function asin "Inverse sine (-1 <= u <= 1)"
    extends Modelica.Icons.Function;
    input Real u "Argument in [-1, 1]";
    output Modelica.Units.SI.Angle y "asin(u) in [-pi/2, pi/2]";
  algorithm
    y := .asin(u);
    annotation(Inline=true);
  end asin;

  function acos "Inverse cosine (-1 <= u <= 1)"
    extends Modelica.Icons.Function;
    input Real u "Argument in [-1, 1]";
    output Modelica.Units.SI.Angle y "acos(u) in [0, pi]";
  algorithm
    y := .acos(u);
    annotation(Inline=true);
  end acos;

  function atan "Inverse tangent"
    extends Modelica.Icons.Function;
    input Real u "Argument";
    output Modelica.Units.SI.Angle y "atan(u) in (-pi/2, pi/2)";
  algorithm
    y := .atan(u);
    annotation(Inline=true);
  end atan;

  function atan2 "Four quadrant inverse tangent"
    extends Modelica.Icons.Function;
    input Real u1 "First argument (the 'y' of the angle)";
    input Real u2 "Second argument (the 'x' of the angle)";
    output Modelica.Units.SI.Angle y "Angle of the point (u2, u1), in (-pi, pi]";
  algorithm
    y := .atan2(u1, u2);
    annotation(Inline=true);
  end atan2;

  function sinh "Hyperbolic sine"
    extends Modelica.Icons.Function;
    input Real u "Argument";
    output Real y "sinh(u)";
  algorithm
    y := .sinh(u);
    annotation(Inline=true);
  end sinh;

  function cosh "Hyperbolic cosine"
    extends Modelica.Icons.Function;
    input Real u "Argument";
    output Real y "cosh(u)";
  algorithm
    y := .cosh(u);
    annotation(Inline=true);
  end cosh;

  function tanh "Hyperbolic tangent"
    extends Modelica.Icons.Function;
    input Real u "Argument";
    output Real y "tanh(u)";
  algorithm
    y := .tanh(u);
    annotation(Inline=true);
  end tanh;

  function exp "Exponential, base e"
    extends Modelica.Icons.Function;
    input Real u "Exponent";
    output Real y "e^u";
  algorithm
    y := .exp(u);
    annotation(Inline=true);
  end exp;

  function log "Natural logarithm (u shall be > 0)"
    extends Modelica.Icons.Function;
    input Real u "Argument, > 0";
    output Real y "ln(u)";
  algorithm
    y := .log(u);
    annotation(Inline=true);
  end log;

  function log10 "Base 10 logarithm (u shall be > 0)"
    extends Modelica.Icons.Function;
    input Real u "Argument, > 0";
    output Real y "log10(u)";
  algorithm
    y := .log10(u);
    annotation(Inline=true);
  end log10;

  package Vectors "Functions operating on vectors"
    extends Modelica.Icons.Package;

    function interpolate "Interpolate linearly in a table of strictly increasing abscissas"
      extends Modelica.Icons.Function;
      input Real x[:] "Abscissa values, strictly increasing";
      input Real y[size(x, 1)] "Ordinate values";
      input Real xi "Abscissa at which to interpolate";
      output Real yi "Ordinate at xi (a single point: y[1]; outside x: extrapolated by the first or last segment)";
    algorithm
      assert(size(x, 1) > 0, "The table vectors must have at least 1 entry.");
      // a single point gives a constant; else start on the first segment (it also
      // extrapolates below x[1]) and move to every later segment whose left end xi has
      // passed; the last segment extrapolates above x[end]
      yi := y[1];
      for k in 1:size(x, 1) - 1 loop
        if k == 1 or xi >= x[k] then
          yi := y[k] + (y[k + 1] - y[k])*(xi - x[k])/(x[k + 1] - x[k]);
        end if;
      end for;
    end interpolate;
  end Vectors;

  annotation(Documentation(info="<html><p>Wrappers of the elementary builtin functions, with unit
types on angles.</p></html>"));
end Math;
