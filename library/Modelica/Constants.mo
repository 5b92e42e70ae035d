within Modelica;
package Constants "Mathematical constants, machine limits and physical constants"
  extends Modelica.Icons.Package;
  import Modelica.Units.SI;
  import Modelica.Units.NonSI;

  // Mathematical constants, computed from their defining functions
  final constant Real pi = 2*Modelica.Math.asin(1.0) "Ratio of circumference to diameter of a circle";
  final constant Real e = Modelica.Math.exp(1.0) "Base of the natural logarithm";
  final constant Real gamma = 0.57721566490153286061 "Euler-Mascheroni constant";
  final constant Real D2R(final unit="rad/deg") = pi/180 "Degree to radian";
  final constant Real R2D(final unit="deg/rad") = 180/pi "Radian to degree";

  // Machine limits of IEEE 754 double precision numbers
  final constant Real eps = 2.220446049250313e-16 "Smallest number such that 1.0 + eps <> 1.0";
  final constant Real small = 2.2250738585072014e-308 "Smallest positive normalized number";
  final constant Real inf = 1.7976931348623157e+308 "Largest finite number";
  final constant Integer Integer_inf = 2147483647 "Largest Integer (32 bit)";

  // Physical constants (SI 2019 exact values and CODATA 2018 recommended values)
  final constant SI.Velocity c = 299792458 "Speed of light in vacuum";
  final constant SI.Acceleration g_n = 9.80665 "Standard acceleration of gravity on earth";
  final constant Real G(final unit="m3/(kg.s2)") = 6.67430e-11 "Newtonian constant of gravitation";
  final constant SI.ElectricCharge q = 1.602176634e-19 "Elementary charge";
  final constant Real h(final unit="J.s") = 6.62607015e-34 "Planck constant";
  final constant Real k(final unit="J/K") = 1.380649e-23 "Boltzmann constant";
  final constant Real N_A(final unit="1/mol") = 6.02214076e23 "Avogadro constant";
  final constant SI.FaradayConstant F = q*N_A "Faraday constant, C/mol";
  final constant Real R(final unit="J/(mol.K)") = k*N_A "Molar gas constant";
  final constant Real sigma(final unit="W/(m2.K4)") = 2*pi^5*k^4/(15*h^3*c^2) "Stefan-Boltzmann constant";
  final constant SI.Permeability mu_0 = 1.25663706212e-6 "Magnetic constant";
  final constant Real epsilon_0(final unit="F/m") = 1/(mu_0*c*c) "Electric constant";
  final constant NonSI.Temperature_degC T_zero = -273.15 "Absolute zero temperature in degree Celsius";

  annotation(Documentation(info="<html><p>Constants. <code>pi</code> and <code>e</code> are
evaluated through <code>Modelica.Math</code>; the machine limits are those of IEEE 754 binary64;
the physical constants are the exact SI values of 2019 or the CODATA 2018 values.</p></html>"));
end Constants;
