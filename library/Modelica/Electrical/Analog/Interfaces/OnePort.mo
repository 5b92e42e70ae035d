within Modelica.Electrical.Analog.Interfaces;
partial model OnePort "Two-pin component that stores no charge: the current entering at p leaves at n"
  extends TwoPin;
  SI.Current i "Current through the component from p to n";
equation
  // no charge accumulates: what flows in at p flows out at n
  p.i + n.i = 0;
  // the branch current is the one entering at p
  i = p.i;
end OnePort;
