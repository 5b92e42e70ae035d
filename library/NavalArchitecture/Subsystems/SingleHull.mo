within NavalArchitecture.Subsystems;
model SingleHull "The 2 m ellipsoid mono-hull"
  extends BuoyancyGeneration(redeclare replaceable Components.Hulls.Ellipsoid2mHull hull);
end SingleHull;
