<?xml version="1.0" encoding="UTF-8"?>
<!-- Terminal of the Load FMU (FMI 3.0 terminalsAndIcons schema, which FMI 2.0.4 takes over for the optional
     terminalsAndIcons/ folder): the driving flange as one plug of kind geartrain.rotational_flange.downstream_power,
     the members w (angular velocity [rad/s]) and tau (torque [N.m]) with tau * w the power that flows into the load.
     It fits GearTrain.fmu's output_flange and Motor.fmu's shaft (a plug connects members of the same name). -->
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal name="flange" matchingRule="plug" terminalKind="geartrain.rotational_flange.downstream_power"
        description="Driving flange of the load: takes the angular velocity, returns the coupling torque; tau * w &gt; 0 is power into the load">
      <TerminalMemberVariable variableName="flange.w" memberName="w" variableKind="signal"/>
      <TerminalMemberVariable variableName="flange.tau" memberName="tau" variableKind="signal"/>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
