within Modelica.Mechanics.Rotational.Components;
model ElastoBacklash
  "Backlash in series with a linear spring and damper; the contact torque neither jumps nor pulls"
  parameter SI.RotationalSpringConstant c(final min=Modelica.Constants.small, start=1.0e5)
    "Spring constant of the contact (c > 0 required)";
  parameter SI.RotationalDampingConstant d(final min=0, start=0) "Damping constant of the contact";
  parameter SI.Angle b(final min=0) = 0 "Total backlash";
  parameter SI.Angle phi_rel0 = 0 "Relative angle at the middle of the backlash";
  extends Modelica.Mechanics.Rotational.Interfaces.PartialCompliantWithRelativeStates;
  extends Modelica.Thermal.HeatTransfer.Interfaces.PartialElementaryConditionalHeatPortWithoutT;
protected
  final parameter SI.Angle bMax = b/2 "Upper end of the backlash band of phi_rel - phi_rel0";
  final parameter SI.Angle bMin = -bMax "Lower end of the backlash band of phi_rel - phi_rel0";
  // below this backlash the element is a plain spring-damper (no endless chattering at b = 0)
  constant SI.Angle bEps = 1e-10 "Smallest backlash taken into account";
  SI.Angle phi_diff = phi_rel - phi_rel0 "Relative angle from the middle of the backlash";
  SI.Torque tau_c "Spring torque of the contact";
  SI.Torque tau_d "Damper torque of the contact";
equation
  // spring: compressed by the penetration beyond the band; at initialization the band is
  // replaced by a line of slope c/3 over 1.5*[bMin, bMax] that meets the characteristic at
  // its ends, so that the torque is strictly rising in phi_diff (invertible)
  tau_c = if initial() and abs(phi_diff) <= 1.5*bMax then c/3*phi_diff
          else if phi_diff > bMax then c*(phi_diff - bMax)
          else if phi_diff < bMin then c*(phi_diff - bMin) else 0;
  tau_d = d*w_rel;
  // contact torque: only pushing (zero instead of pulling), and the pushing damper torque is
  // limited by the spring torque, so the torque is zero when contact starts (continuous);
  // no event at contact, since the torque is continuous there
  tau = if b <= bEps or initial() then tau_c + tau_d
        else if noEvent(phi_diff > bMax) then
          smooth(0, noEvent(if tau_c + tau_d <= 0 then 0 else tau_c + min(tau_c, tau_d)))
        else if noEvent(phi_diff < bMin) then
          smooth(0, noEvent(if tau_c + tau_d >= 0 then 0 else tau_c + max(tau_c, tau_d)))
        else 0;
  // the part of the transmitted torque that is not the spring's is dissipated
  lossPower = (tau - tau_c)*w_rel;
end ElastoBacklash;
