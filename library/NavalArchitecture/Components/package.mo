within NavalArchitecture;
package Components "Level 4: the boat's components, one sub-package per component type (records, a partial component, complete components)"
  extends Modelica.Icons.Package;
end Components;
