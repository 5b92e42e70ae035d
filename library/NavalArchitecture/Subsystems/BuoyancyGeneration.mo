within NavalArchitecture.Subsystems;
partial model BuoyancyGeneration "A single hull on the frame (the paper's subsystem)"
  extends Interfaces.PartialBuoyancy;
  replaceable Components.Hulls.PartialHull hull constrainedby Components.Hulls.PartialHull "The hull";
equation
  connect(hull.frame_a, frame_a);
  draft = hull.draft;
  resistance = hull.R;
end BuoyancyGeneration;
