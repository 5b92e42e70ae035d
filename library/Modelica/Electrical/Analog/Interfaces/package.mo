within Modelica.Electrical.Analog;
package Interfaces "Pins and partial models of analog components"
  extends Modelica.Icons.InterfacesPackage;
end Interfaces;
