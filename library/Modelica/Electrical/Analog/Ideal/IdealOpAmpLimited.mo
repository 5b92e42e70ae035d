within Modelica.Electrical.Analog.Ideal;
model IdealOpAmpLimited "Ideal operational amplifier whose output is limited to the potentials of VMin and VMax"
  Modelica.Electrical.Analog.Interfaces.PositivePin in_p "Non-inverting input";
  Modelica.Electrical.Analog.Interfaces.NegativePin in_n "Inverting input";
  Modelica.Electrical.Analog.Interfaces.PositivePin out "Output";
  Modelica.Electrical.Analog.Interfaces.PositivePin VMax "Upper limit of the output potential";
  Modelica.Electrical.Analog.Interfaces.NegativePin VMin "Lower limit of the output potential";
  SI.Voltage vin "Input voltage in_p.v - in_n.v";
protected
  // Curve parameter of the transfer characteristic: for |s| <= 1 the amplifier is in its
  // linear (nullator) range, input voltage zero and output anywhere between the limits;
  // beyond, the output sits at a limit and the input voltage is |s| - 1 in that direction.
  Real s(start=0, final unit="1") "Curve parameter of the characteristic";
  constant SI.Voltage unitVoltage = 1 "One volt, to give s the unit 1";
equation
  // the inputs and the limit pins draw no current
  in_p.i = 0;
  in_n.i = 0;
  VMax.i = 0;
  VMin.i = 0;
  vin = in_p.v - in_n.v;
  // input voltage along the characteristic
  vin = unitVoltage*smooth(0, if s > 1 then s - 1 else if s < -1 then s + 1 else 0);
  // output potential along the characteristic: linear between the limits in the middle range
  out.v = smooth(0, if s > 1 then VMax.v else if s < -1 then VMin.v
    else (VMax.v + VMin.v)/2 + s*(VMax.v - VMin.v)/2);
end IdealOpAmpLimited;
