within NavalArchitecture;
package Subsystems "Level 3: assemblies of components (solar to electrical, electrical to thrust, buoyancy generation, overhead structures, wind to electrical)"
  extends Modelica.Icons.Package;
end Subsystems;
