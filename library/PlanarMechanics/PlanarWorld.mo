within PlanarMechanics;
model PlanarWorld "Planar world coordinate system, gravity field and default animation settings"
  parameter SI.Acceleration g[2] = {0, -9.81}
    "Constant gravity acceleration vector, resolved in the world frame";
  parameter Boolean enableAnimation = true
    "= true, if animation of all components is enabled (no animation in pymodelica_lite)"
    annotation(Evaluate=true, HideResult=true);
  parameter Boolean animateWorld = true
    "= true, if the world coordinate system shall be visualized"
    annotation(HideResult=true);
  parameter Boolean animateGravity = true
    "= true, if the gravity field shall be visualized" annotation(HideResult=true);
  parameter String label1 = "x" "Label of the horizontal axis in the icon";
  parameter String label2 = "y" "Label of the vertical axis in the icon";
  parameter SI.Length nominalLength = 1 "\"Nominal\" length of the planar mechanics";
  parameter SI.Length axisLength = nominalLength/2 "Length of the world axes arrows";
  parameter SI.Length defaultZPosition = 0 "Default for the z positions of all elements";
  parameter SI.Length defaultJointLength = nominalLength/10
    "Default for the fixed length of a shape representing a joint";
  parameter SI.Length defaultJointWidth = nominalLength/10
    "Default for the fixed width of a shape representing a joint";
  parameter SI.Diameter defaultBodyDiameter = nominalLength/9
    "Default for the diameter of the sphere representing the centre of mass of a body";
  parameter Real defaultWidthFraction(unit="1") = 20
    "Default for the shape width as a fraction of the shape length";
  parameter SI.Diameter defaultArrowDiameter = nominalLength/40
    "Default for the arrow diameter (of forces, torques, sensors)";
  parameter Real defaultN_to_m(unit="N/m", min=0) = 1000
    "Default scaling of force arrows (length = force/defaultN_to_m)";
  parameter Real defaultNm_to_m(unit="N.m/m", min=0) = 1000
    "Default scaling of torque arrows (length = torque/defaultNm_to_m)";
  annotation(defaultComponentName="planarWorld", defaultComponentPrefixes="inner",
    missingInnerMessage="No \"planarWorld\" component is defined: declare 'inner PlanarMechanics.PlanarWorld planarWorld' in the top-level model (the gravity field of the plane)",
    Documentation(info="<html><p>The world frame of the plane, fixed in ground, and the uniform
gravity field <code>g</code> that acts on every <code>Parts.Body</code>. Use it as
<code>inner PlanarMechanics.PlanarWorld planarWorld</code> at the top of a model; the
components reach it as <code>outer PlanarWorld planarWorld</code>.</p></html>"));
end PlanarWorld;
