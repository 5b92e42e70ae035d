within Modelica.Electrical.Analog.Ideal;
model IdealDiode "Ideal diode: blocks below the knee voltage, conducts above it"
  extends Modelica.Electrical.Analog.Interfaces.IdealSemiconductor;
equation
  // blocking exactly on the part of the characteristic below the knee point
  off = s < 0;
end IdealDiode;
