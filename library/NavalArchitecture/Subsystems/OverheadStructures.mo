within NavalArchitecture.Subsystems;
partial model OverheadStructures "The overhead component of choice on the frame"
  extends Interfaces.PartialOverheadStructure;
  replaceable Components.Overhead.PartialOverhead overhead constrainedby Components.Overhead.PartialOverhead "Overhead";
equation
  connect(overhead.frame_a, frame_a);
end OverheadStructures;
