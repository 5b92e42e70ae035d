within Modelica.Electrical.Analog.Examples.OpAmps;
package OpAmpCircuits "Operational amplifier circuits used by the examples"
  extends Modelica.Icons.VariantsPackage;
end OpAmpCircuits;
