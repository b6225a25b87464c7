<?xml version="1.0" encoding="UTF-8"?>
<!-- Terminal of the Motor FMU (FMI 3.0 terminalsAndIcons schema, which FMI 2.0.4 takes over for the optional
     terminalsAndIcons/ folder): the shaft as one plug of kind geartrain.rotational_flange.downstream_power, the
     members w (angular velocity [rad/s]) and tau (torque [N.m]) with tau * w the power that flows from the motor into
     the driven side. It fits GearTrain.fmu's input_flange and Load.fmu's flange (a plug connects members of the same
     name). -->
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal name="shaft" matchingRule="plug" terminalKind="geartrain.rotational_flange.downstream_power"
        description="Motor shaft: returns the angular velocity, takes the load torque; tau * w &gt; 0 is power out of the motor">
      <TerminalMemberVariable variableName="shaft.w" memberName="w" variableKind="signal"/>
      <TerminalMemberVariable variableName="shaft.tau" memberName="tau" variableKind="signal"/>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
