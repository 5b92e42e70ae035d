within NavalArchitecture;
package Functions "Hydrodynamic and geometric laws of the components, as functions (each tested against its published form)"
  extends Modelica.Icons.Package;

  function ittc57 "ITTC-1957 model-ship correlation line: friction coefficient Cf(Re)"
    input Real Re "Reynolds number V*Lwl/nu";
    input Real Re_min = 1e4 "Regularisation: below about this Re the line is replaced smoothly by its value near Re_min (the line is singular at Re = 100 and at rest)";
    output Real Cf "Friction coefficient";
  protected
    Real Re_reg "Reynolds number bounded away from 0 (sqrt(Re^2 + Re_min^2))";
  algorithm
    // regularised Reynolds number: equals Re to a relative 5e-5 above 100*Re_min (Cf to 1e-5 at Re = 1e6), Re_min at rest
    Re_reg := sqrt(Re^2 + Re_min^2);
    // ITTC-57: Cf = 0.075/(log10(Re) - 2)^2
    Cf := 0.075/(log10(Re_reg) - 2)^2;
  end ittc57;

  function thomsenEllipsoidArea "Surface area of a full ellipsoid, Knud Thomsen's approximation (relative error below 1.1 %)"
    input SI.Length a "Semi-axis";
    input SI.Length b "Semi-axis";
    input SI.Length c "Semi-axis";
    input Real p = 1.6075 "Thomsen's exponent (1.6 in the paper's eq. 8; 1.6075 gives the 1.061 % bound)";
    output SI.Area S "Surface area";
  algorithm
    // S = 4 pi ((a^p b^p + a^p c^p + b^p c^p)/3)^(1/p)
    S := 4*Modelica.Constants.pi*(((a*b)^p + (a*c)^p + (b*c)^p)/3)^(1/p);
  end thomsenEllipsoidArea;

  function ellipsoidCapVolume "Volume of the cap of an ellipsoid below a horizontal plane at depth h above its lowest point"
    input SI.Length a "Horizontal semi-axis (length/2)";
    input SI.Length b "Horizontal semi-axis (beam/2)";
    input SI.Length c "Vertical semi-axis (height/2)";
    input SI.Length h "Immersion depth of the lowest point (draft), clipped to [0, 2c]";
    output SI.Volume V "Immersed volume";
  protected
    SI.Length hc "Draft clipped to the ellipsoid's height";
  algorithm
    hc := min(max(h, 0), 2*c);
    // integral of the elliptic cross-section pi a b (1 - (z/c)^2) from z = -c to -c + hc:
    // V = pi a b hc^2 (3c - hc)/(3c^2); half immersion 2/3 pi a b c, full 4/3 pi a b c
    V := Modelica.Constants.pi*a*b*hc^2*(3*c - hc)/(3*c^2);
  end ellipsoidCapVolume;

  function ellipsoidWaterplaneArea "Area of the horizontal section of an ellipsoid at depth h above its lowest point (dV/dh)"
    input SI.Length a "Horizontal semi-axis";
    input SI.Length b "Horizontal semi-axis";
    input SI.Length c "Vertical semi-axis";
    input SI.Length h "Depth of the section above the lowest point";
    output SI.Area A "Waterplane area";
  protected
    SI.Length hc "Depth clipped to the ellipsoid's height";
  algorithm
    hc := min(max(h, 0), 2*c);
    A := Modelica.Constants.pi*a*b*hc*(2*c - hc)/c^2;
  end ellipsoidWaterplaneArea;

  function polynomial "Value of c[1] + c[2] x + c[3] x^2 + ... (Horner's scheme)"
    input Real c[:] "Coefficients, constant term first";
    input Real x "Argument";
    output Real y "Value";
  algorithm
    y := 0;
    for k in size(c, 1):-1:1 loop
      y := y*x + c[k];
    end for;
  end polynomial;

  function wageningenKT "Wageningen B-series thrust coefficient polynomial (Oosterveld and van Oossanen 1975) collapsed to a cubic in J"
    input Real PD "Pitch-diameter ratio P/D (0.5 .. 1.4)";
    input Real AEA0 "Expanded blade area ratio AE/A0 (0.3 .. 1.05)";
    input Real Z "Number of blades (2 .. 7)";
    output Real kt[5] "KT = kt[1] + kt[2] J + kt[3] J^2 + kt[4] J^3 (+ kt[5] J^4 = 0)";
  protected
    // KT = sum C J^s (P/D)^t (AE/A0)^u Z^v, 39 terms, Reynolds number 2e6: the coefficient
    // table of Oosterveld and van Oossanen (1975), as tabulated by Bernitsas, Ray and Kinley
    // (1981), grouped here by the power s of J (rows: C, t, u, v)
    constant Real C0[17] = {0.00880496, 0.166351, 0.158114, 0.415437, 0.0144043, 0.0143481,
        -0.0125894, -0.133698, 0.00638407, -0.0507214, -0.00841728, -0.0317791,
        -0.00410798, -0.000606848, 0.000690904, 0.00421749, -0.00146564};
    constant Integer T0[17] = {0, 1, 2, 2, 0, 1, 0, 3, 6, 0, 3, 3, 2, 0, 0, 3, 3};
    constant Integer U0[17] = {0, 0, 0, 1, 0, 0, 1, 0, 0, 2, 0, 1, 2, 0, 1, 1, 2};
    constant Integer V0[17] = {0, 0, 0, 0, 1, 1, 1, 0, 0, 0, 1, 1, 1, 2, 2, 2, 2};
    constant Real C1[10] = {-0.204554, -0.481497, 0.0606826, 0.0109689, 0.010465, 0.0168424,
        0.018604, -0.0049819, -0.00163652, -0.000328787};
    constant Integer T1[10] = {0, 1, 1, 0, 6, 3, 0, 0, 2, 6};
    constant Integer U1[10] = {0, 1, 0, 1, 2, 0, 2, 0, 0, 0};
    constant Integer V1[10] = {0, 0, 1, 1, 0, 1, 1, 2, 2, 2};
    constant Real C2[7] = {-0.147581, -0.0530054, -0.00132718, 0.0854559, -0.00648272, 0.0025983,
        0.000116502};
    constant Integer T2[7] = {0, 0, 6, 0, 6, 0, 6};
    constant Integer U2[7] = {1, 0, 0, 2, 2, 0, 0};
    constant Integer V2[7] = {0, 1, 0, 0, 0, 2, 2};
    constant Real C3[5] = {0.168496, -0.0504475, -0.00102296, -0.000560528, 5.65229e-05};
    constant Integer T3[5] = {0, 0, 3, 0, 6};
    constant Integer U3[5] = {1, 2, 0, 0, 1};
    constant Integer V3[5] = {0, 0, 1, 2, 2};
  algorithm
    kt := zeros(5);
    for k in 1:17 loop
      kt[1] := kt[1] + C0[k]*PD^T0[k]*AEA0^U0[k]*Z^V0[k];
    end for;
    for k in 1:10 loop
      kt[2] := kt[2] + C1[k]*PD^T1[k]*AEA0^U1[k]*Z^V1[k];
    end for;
    for k in 1:7 loop
      kt[3] := kt[3] + C2[k]*PD^T2[k]*AEA0^U2[k]*Z^V2[k];
    end for;
    for k in 1:5 loop
      kt[4] := kt[4] + C3[k]*PD^T3[k]*AEA0^U3[k]*Z^V3[k];
    end for;
  end wageningenKT;

  function wageningenKQ "Wageningen B-series torque coefficient polynomial (Oosterveld and van Oossanen 1975) collapsed to a cubic in J"
    input Real PD "Pitch-diameter ratio P/D (0.5 .. 1.4)";
    input Real AEA0 "Expanded blade area ratio AE/A0 (0.3 .. 1.05)";
    input Real Z "Number of blades (2 .. 7)";
    output Real kq[5] "KQ = kq[1] + kq[2] J + kq[3] J^2 + kq[4] J^3 (+ kq[5] J^4 = 0)";
  protected
    // KQ = sum C J^s (P/D)^t (AE/A0)^u Z^v, 47 terms, Reynolds number 2e6: the coefficient
    // table of Oosterveld and van Oossanen (1975), as tabulated by Bernitsas, Ray and Kinley
    // (1981), grouped here by the power s of J (rows: C, t, u, v)
    constant Real C0[20] = {0.00379368, 0.00344778, -0.0408811, 0.188561, 0.00513696, -0.0269403,
        0.0161886, 0.015896, -0.0502782, -0.0397722, -0.00350024, -0.000313912,
        -0.00142121, 0.0126803, 0.00334268, 0.00155334, 0.000302683, -0.0001843,
        -0.000425399, -0.0004659};
    constant Integer T0[20] = {0, 2, 1, 2, 1, 2, 3, 0, 1, 3, 6, 6, 6, 2, 6, 2, 6, 0, 3, 6};
    constant Integer U0[20] = {0, 0, 1, 1, 0, 1, 1, 2, 2, 2, 2, 0, 1, 2, 2, 1, 1, 2, 2, 2};
    constant Integer V0[20] = {0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 2};
    constant Real C1[11] = {-0.032241, -0.108009, -0.00370871, 0.0209449, 0.00438388, 0.00318086,
        0.0471729, -0.00383637, -0.00183491, 0.000269551, 5.54194e-05};
    constant Integer T1[11] = {1, 1, 0, 1, 1, 3, 0, 0, 1, 0, 6};
    constant Integer U1[11] = {0, 1, 0, 0, 1, 1, 2, 2, 0, 1, 2};
    constant Integer V1[11] = {0, 0, 1, 1, 1, 0, 0, 1, 2, 2, 2};
    constant Real C2[7] = {0.00886523, -0.0885381, 0.00474319, -0.00723408, 0.0417122, -0.00318278,
        0.00083265};
    constant Integer T2[7] = {0, 1, 1, 0, 2, 3, 0};
    constant Integer U2[7] = {0, 1, 0, 1, 2, 2, 1};
    constant Integer V2[7] = {0, 0, 1, 1, 0, 1, 2};
    constant Real C3[9] = {0.0558082, 0.0196283, -0.030055, -0.0106854, 0.00110903, 0.0035985,
        0.000112451, -2.97228e-05, 8.69243e-05};
    constant Integer T3[9] = {0, 0, 1, 0, 3, 0, 2, 6, 3};
    constant Integer U3[9] = {1, 2, 2, 0, 0, 1, 0, 0, 2};
    constant Integer V3[9] = {0, 0, 0, 1, 1, 1, 2, 2, 2};
  algorithm
    kq := zeros(5);
    for k in 1:20 loop
      kq[1] := kq[1] + C0[k]*PD^T0[k]*AEA0^U0[k]*Z^V0[k];
    end for;
    for k in 1:11 loop
      kq[2] := kq[2] + C1[k]*PD^T1[k]*AEA0^U1[k]*Z^V1[k];
    end for;
    for k in 1:7 loop
      kq[3] := kq[3] + C2[k]*PD^T2[k]*AEA0^U2[k]*Z^V2[k];
    end for;
    for k in 1:9 loop
      kq[4] := kq[4] + C3[k]*PD^T3[k]*AEA0^U3[k]*Z^V3[k];
    end for;
  end wageningenKQ;

  annotation(Documentation(info="<html><p>The laws the hull and propeller components use, each a
function so that it can be tested alone at fixed operating points.</p></html>"));
end Functions;
