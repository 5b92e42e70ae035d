within Modelica.Electrical.Analog.Basic;
model TranslationalEMF "Ideal electromechanical converter between an electrical branch and a translating flange"
  parameter Boolean useSupport = false "If true, the support flange exists; else the housing is fixed"
    annotation(Evaluate=true, HideResult=true);
  parameter SI.ElectricalForceConstant k(start=1) "Force per current (= back-EMF per velocity)";
  SI.Voltage v "Voltage p.v - n.v";
  SI.Current i "Current from p to n";
  SI.Position s "Position of the flange relative to the support";
  SI.Velocity vel "Velocity of the flange relative to the support";
  SI.Force f "Force on the flange (flange.f)";
  SI.Force fElectrical "Force produced by the current (= -f)";
  Interfaces.PositivePin p "Positive pin";
  Interfaces.NegativePin n "Negative pin";
  Modelica.Mechanics.Translational.Interfaces.Flange_b flange "Moving flange";
  Modelica.Mechanics.Translational.Interfaces.Support support if useSupport "Optional housing";
protected
  Modelica.Mechanics.Translational.Components.Fixed fixed if not useSupport "Fixed housing without a support flange";
  Modelica.Mechanics.Translational.Interfaces.InternalSupport internalSupport(f=-f)
    "Housing seen from the equations: the reaction force -f goes to it";
equation
  // electrical branch: voltage and a current that passes through
  v = p.v - n.v;
  p.i + n.i = 0;
  i = p.i;
  // kinematics relative to the housing
  s = flange.s - internalSupport.s;
  vel = der(s);
  // induced voltage proportional to the velocity
  v = k*vel;
  // force on the flange from the current; electrical power v*i equals mechanical power -f*vel
  f = -k*i;
  fElectrical = -f;
  flange.f = f;
  connect(internalSupport.flange, support);
  connect(internalSupport.flange, fixed.flange);
end TranslationalEMF;
