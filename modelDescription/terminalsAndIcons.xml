<?xml version="1.0" encoding="UTF-8"?>
<!-- Terminals of the GearTrain FMU (FMI 3.0 terminalsAndIcons schema, which FMI 2.0.4 takes over for the optional
     terminalsAndIcons/ folder; the one file serves the FMI 2.0 and the FMI 3.0 archive, whose flange variables
     have the same names). Each flange is one plug of kind geartrain.rotational_flange.downstream_power: the members
     w (angular velocity [rad/s]) and tau (torque [N.m]), with tau * w the power that flows across the flange from
     the driving side (motor) to the driven side (load), so that power into the gearbox at the input flange and out of
     it at the output flange is positive (model documentation §14.4, in documentation/index.html). The members are
     those of coupling = speed_torque, as in GearTrain_OspModelDescription.xml: the input flange takes w and returns
     tau, the output flange takes tau and returns w. A plug connects members of the same name, so the input flange
     fits Motor.fmu's shaft and the output flange fits Load.fmu's flange. -->
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal name="input_flange" matchingRule="plug" terminalKind="geartrain.rotational_flange.downstream_power"
        description="Input flange (coupling = speed_torque): takes the driving side's angular velocity, returns the reaction torque; tau * w &gt; 0 is power into the gearbox">
      <TerminalMemberVariable variableName="w_in" memberName="w" variableKind="signal"/>
      <TerminalMemberVariable variableName="input_shaft.tau" memberName="tau" variableKind="signal"/>
    </Terminal>
    <Terminal name="output_flange" matchingRule="plug" terminalKind="geartrain.rotational_flange.downstream_power"
        description="Output flange (coupling = speed_torque): takes the driven side's torque, returns the angular velocity; tau * w &gt; 0 is power out of the gearbox">
      <TerminalMemberVariable variableName="output_shaft.w" memberName="w" variableKind="signal"/>
      <TerminalMemberVariable variableName="T_out" memberName="tau" variableKind="signal"/>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
