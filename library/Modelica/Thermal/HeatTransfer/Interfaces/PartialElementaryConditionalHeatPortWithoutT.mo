within Modelica.Thermal.HeatTransfer.Interfaces;
partial model PartialElementaryConditionalHeatPortWithoutT
  "Optional heat port taking the dissipated power (temperature of the component not needed)"
  parameter Boolean useHeatPort = false "If true, the heat port exists" annotation(Evaluate=true, HideResult=true);
  HeatPort_a heatPort(final Q_flow=-lossPower) if useHeatPort "Optional port receiving the losses";
  SI.Power lossPower "Dissipated power leaving the component (> 0)";
end PartialElementaryConditionalHeatPortWithoutT;
