within Modelica.Mechanics.Translational.Interfaces;
connector Flange "Translational flange (common base of all translational connectors)"
  SI.Position s "Absolute position of the flange";
  flow SI.Force f "Cut force, positive when acting on the component in axis direction";
end Flange;
