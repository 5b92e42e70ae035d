within Modelica.Mechanics.Rotational.Interfaces;
partial model PartialFriction
  "Coulomb friction with stuck and sliding modes: the mode logic, for a subclass that defines the friction torque"
  parameter SI.AngularVelocity w_small = 1.0e10
    "Relative speed below which a velocity jump (reinit) does not by itself reverse the sliding direction";
  // defined by the subclass
  SI.AngularVelocity w_relfric "Relative angular velocity of the friction surfaces";
  SI.AngularAcceleration a_relfric "Relative angular acceleration of the friction surfaces";
  SI.Torque tau0 "Friction torque at w_relfric = 0 when sliding starts (sliding friction at rest)";
  SI.Torque tau0_max "Largest friction torque the stuck element can transmit (static friction)";
  Boolean free "True if the friction surfaces do not touch (no friction torque)";
  // defined here
  Real sa(final unit="1")
    "Path parameter of the characteristic a_relfric = f(sa): the torque (in N.m) while stuck";
  Boolean startForward(start=false, fixed=true) "True while stuck surfaces break away forward (w_relfric = 0)";
  Boolean startBackward(start=false, fixed=true) "True while stuck surfaces break away backward (w_relfric = 0)";
  Boolean locked(start=false) "True if the surfaces stick together (w_relfric = 0 and not breaking away)";
  constant Integer Unknown = 3 "Value of mode: not known";
  constant Integer Free = 2 "Value of mode: surfaces apart";
  constant Integer Forward = 1 "Value of mode: sliding forward, w_relfric > 0";
  constant Integer Stuck = 0 "Value of mode: w_relfric = 0 (stuck or breaking away)";
  constant Integer Backward = -1 "Value of mode: sliding backward, w_relfric < 0";
  Integer mode(final min=Backward, final max=Unknown, start=Unknown, fixed=true)
    "Mode of the friction (-1 backward, 0 stuck, 1 forward, 2 free, 3 unknown)";
protected
  constant SI.AngularAcceleration unitAngularAcceleration = 1 "One rad/s2, to make sa dimensionless";
  constant SI.Torque unitTorque = 1 "One N.m, to make sa dimensionless";
equation
  // Break-away: a stuck element starts to slide once the torque it would have to hold, sa,
  // exceeds the static limit tau0_max (and keeps breaking away while sa stays above the
  // sliding friction tau0); a sliding element whose speed jumps across -w_small/w_small
  // reverses; at the start a nonzero speed means sliding in its direction.
  startForward = pre(mode) == Stuck and (sa > tau0_max/unitTorque or pre(startForward)
      and sa > tau0/unitTorque)
    or pre(mode) == Backward and w_relfric > w_small
    or initial() and w_relfric > 0;
  startBackward = pre(mode) == Stuck and (sa < -tau0_max/unitTorque or pre(startBackward)
      and sa < -tau0/unitTorque)
    or pre(mode) == Forward and w_relfric < -w_small
    or initial() and w_relfric < 0;
  // stuck: in contact, neither sliding nor breaking away
  locked = not free and not (pre(mode) == Forward or startForward or pre(mode) == Backward
    or startBackward);
  // The characteristic as a curve in sa: stuck, the acceleration is zero and sa is the torque;
  // free, the acceleration is sa (and the torque zero); sliding forward (backward), the
  // acceleration is sa shifted by the static limit, so that the curve is continuous at the
  // break-away points.
  a_relfric/unitAngularAcceleration =
    if locked then 0
    elseif free then sa
    elseif startForward then sa - tau0_max/unitTorque
    elseif startBackward then sa + tau0_max/unitTorque
    elseif pre(mode) == Forward then sa - tau0_max/unitTorque
    elseif pre(mode) == Backward then sa + tau0_max/unitTorque
    else sa - sign(w_relfric)*tau0_max/unitTorque;
  // The mode follows the sign of the speed once sliding has started in that direction;
  // otherwise the element is stuck.
  mode = if free then Free
    elseif (pre(mode) == Forward or pre(mode) == Free or startForward) and w_relfric > 0 then Forward
    elseif (pre(mode) == Backward or pre(mode) == Free or startBackward) and w_relfric < 0 then Backward
    else Stuck;
end PartialFriction;
