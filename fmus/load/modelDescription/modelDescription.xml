<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Load"
  guid="{b6e1d3f4-2a7c-4e58-9f03-7c1a5b8d2e96}"
  description="Driven machine with the torque law T = T0 + c w^2 (fan or vehicle-like) on an inertia, behind a compliant coupling: speed in, coupling torque out. Torques positive when power flows into the load."
  version="0.1.0"
  generationTool="Load (hand-written model description)"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="Load"
    canHandleVariableCommunicationStepSize="true"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="1"/>
  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="N.m.s2/rad2"><BaseUnit kg="1" m="2" rad="-2"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialisation and parameter changes"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard (a step that cannot be completed)"/>
    <Category name="logStatusError" description="Calls that return fmi2Error (bad input, illegal call sequence)"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal"/>
    <Category name="logCalls" description="Every FMI function call"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="3" stepSize="0.0001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="flange.w" valueReference="1" causality="input" variability="continuous"
      description="Speed of the driving flange [rad/s] (the input flange of the load), positive in the direction of rotation of the drive train">
      <Real unit="rad/s" displayUnit="rpm" start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="flange.tau" valueReference="2" causality="output" variability="continuous"
      description="Coupling torque at the flange [N.m]: the torque the load takes from the driving side, positive when the power flange.tau*flange.w flows into the load; depends directly on flange.w through the coupling damper">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="flange.phi" valueReference="3" causality="output" variability="continuous"
      description="Flange angle integrated from flange.w [rad], 0 at the start time">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="load.w" valueReference="4" causality="output" variability="continuous"
      description="Speed of the load inertia [rad/s]">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="load.phi" valueReference="5" causality="output" variability="continuous"
      description="Angle of the load inertia [rad], 0 at the start time">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="load.tau" valueReference="6" causality="output" variability="continuous"
      description="Load torque T0 tanh(w/w_s) + c w|w| at the load speed [N.m], opposing rotation">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="load.J" valueReference="7" causality="parameter" variability="fixed"
      description="Inertia of the driven machine [kg.m2]">
      <Real unit="kg.m2" min="1e-06" start="0.1"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="load.T0" valueReference="8" causality="parameter" variability="tunable"
      description="Speed-independent part T0 of the load torque [N.m] (default: 10 % of 265 N.m at the gearbox output at motor 40 Hz)">
      <Real unit="N.m" min="0" start="26.5"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="load.c" valueReference="9" causality="parameter" variability="tunable"
      description="Quadratic coefficient c of the load torque [N.m.s2/rad2] (default: T0 + c w^2 = 265 N.m at w = 2 pi 40 / 39.4 rad/s)">
      <Real unit="N.m.s2/rad2" min="0" start="5.861"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="load.smoothing_speed" valueReference="10" causality="parameter" variability="fixed"
      description="Speed over which T0 is smoothed through zero (tanh) [rad/s]">
      <Real unit="rad/s" displayUnit="rpm" min="1e-09" start="0.01"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="coupling.stiffness" valueReference="11" causality="parameter" variability="fixed"
      description="Torsional stiffness k of the coupling between the flange and the load inertia [N.m/rad]">
      <Real unit="N.m/rad" min="1e-06" start="10000"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="coupling.damping" valueReference="12" causality="parameter" variability="fixed"
      description="Torsional damping d of the coupling [N.m.s/rad]">
      <Real unit="N.m.s/rad" min="0" start="20"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="load.w_start" valueReference="13" causality="parameter" variability="fixed"
      description="Speed of the load inertia at the start time [rad/s] (the coupling starts untwisted)">
      <Real unit="rad/s" displayUnit="rpm" start="0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="solver.max_step" valueReference="14" causality="parameter" variability="fixed"
      description="Largest internal step of the fixed-step RK4 [s]; each communication step is split into equal steps no longer than this">
      <Real unit="s" min="1e-09" max="1" start="1e-05"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="3" dependencies="" dependenciesKind=""/>
      <Unknown index="4" dependencies="" dependenciesKind=""/>
      <Unknown index="5" dependencies="" dependenciesKind=""/>
      <Unknown index="6" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2" dependencies="1 12 13" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="3" dependencies="" dependenciesKind=""/>
      <Unknown index="4" dependencies="13" dependenciesKind="dependent"/>
      <Unknown index="5" dependencies="" dependenciesKind=""/>
      <Unknown index="6" dependencies="8 9 10 13" dependenciesKind="dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
