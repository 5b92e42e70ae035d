within Modelica.Mechanics.MultiBody;
package Types "Enumerations that select the frame in which a vector is resolved"
  extends Modelica.Icons.TypesPackage;

  type ResolveInFrameA = enumeration(
      world "Resolve in the world frame",
      frame_a "Resolve in frame_a",
      frame_resolve "Resolve in frame_resolve (frame_resolve must be connected)")
    "Frame in which an absolute vector measured at frame_a is resolved" annotation(Evaluate=true);

  type ResolveInFrameB = enumeration(
      world "Resolve in the world frame",
      frame_b "Resolve in frame_b",
      frame_resolve "Resolve in frame_resolve (frame_resolve must be connected)")
    "Frame in which an absolute vector acting at frame_b is resolved" annotation(Evaluate=true);

  type ResolveInFrameAB = enumeration(
      world "Resolve in the world frame",
      frame_a "Resolve in frame_a",
      frame_b "Resolve in frame_b",
      frame_resolve "Resolve in frame_resolve (frame_resolve must be connected)")
    "Frame in which a relative vector between frame_a and frame_b is resolved" annotation(Evaluate=true);

  annotation(Documentation(info="<html><p>The enumerations are evaluated at translation time
(<code>Evaluate=true</code>): they select equations, not values.</p></html>"));
end Types;
