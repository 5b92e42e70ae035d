within NavalArchitecture.Subsystems;
model Catamaran "Two floats side by side on the same frame (in the plane they share x and y)"
  extends Interfaces.PartialBuoyancy;
  replaceable Components.Hulls.Catamaran2mFloat port constrainedby Components.Hulls.PartialHull "Port float";
  replaceable Components.Hulls.Catamaran2mFloat starboard constrainedby Components.Hulls.PartialHull "Starboard float";
equation
  connect(port.frame_a, frame_a);
  connect(starboard.frame_a, frame_a);
  draft = port.draft;
  resistance = port.R + starboard.R;
end Catamaran;
