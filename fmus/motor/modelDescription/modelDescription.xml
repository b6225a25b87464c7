<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Motor"
  guid="{3f0c7a52-9d1e-4b6a-8c2f-5e7d9a1b4c60}"
  description="Speed-controlled electric drive: rotor inertia, PI speed controller with torque limit and anti-windup, set-point ramp (run-up, steady, coast-down), current proxy. Torques positive when power flows from the motor into the load."
  version="0.1.0"
  generationTool="Motor (hand-written model description)"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="Motor"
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
    <Unit name="A"><BaseUnit A="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="N.m/A"><BaseUnit kg="1" m="2" s="-2" A="-1"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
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
    <ScalarVariable name="shaft.tau" valueReference="1" causality="input" variability="continuous"
      description="Load torque on the motor shaft (the reaction of the driven machine) [N.m]; positive when it opposes positive rotation, i.e. the power shaft.tau*shaft.w flows out of the motor into the load">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="shaft.w" valueReference="2" causality="output" variability="continuous"
      description="Shaft (rotor) speed [rad/s], positive in the direction of rotation of the drive train">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="shaft.phi" valueReference="3" causality="output" variability="continuous"
      description="Shaft (rotor) angle [rad], 0 at the start time, same sign as shaft.w">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="airgap.tau" valueReference="4" causality="output" variability="continuous"
      description="Air-gap (electromagnetic) torque on the rotor [N.m]: the PI controller's command limited to +-controller.torque_limit; positive drives positive rotation">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="current" valueReference="5" causality="output" variability="continuous"
      description="Current proxy airgap.tau / torque_constant [A] (the torque-producing current of a field-oriented drive)">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="setpoint.w" valueReference="6" causality="output" variability="continuous"
      description="Speed set-point of the ramp at the current time [rad/s]">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="rotor.J" valueReference="7" causality="parameter" variability="fixed"
      description="Rotor inertia [kg.m2]; small because the gearbox input inertia J_I1 = 0.056 kg.m2 of the paper already lumps the motor side">
      <Real unit="kg.m2" min="1e-06" start="0.005"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="torque_constant" valueReference="8" causality="parameter" variability="fixed"
      description="Torque constant k_t [N.m/A] of the current proxy">
      <Real unit="N.m/A" min="1e-06" start="1"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="controller.kp" valueReference="9" causality="parameter" variability="tunable"
      description="Proportional gain of the PI speed controller [N.m.s/rad] (2 zeta omega_n J with zeta = 0.7, omega_n = 2 pi 50 Hz, J = 0.061 kg.m2)">
      <Real unit="N.m.s/rad" min="0" start="26.83"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="controller.ki" valueReference="10" causality="parameter" variability="tunable"
      description="Integral gain of the PI speed controller [N.m/rad] (omega_n^2 J)">
      <Real unit="N.m/rad" min="0" start="6020"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="controller.torque_limit" valueReference="11" causality="parameter" variability="tunable"
      description="Limit of the air-gap torque [N.m] (about 3 times the paper's input torque 6.5 N.m)">
      <Real unit="N.m" min="1e-06" start="20"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="controller.tracking_time" valueReference="12" causality="parameter" variability="tunable"
      description="Anti-windup tracking time T_t [s] of the back-calculation (kp/ki)">
      <Real unit="s" min="1e-09" start="0.004456"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="setpoint.speed" valueReference="13" causality="parameter" variability="tunable"
      description="Steady speed set-point [rad/s] (2 pi 40 Hz: the paper's motor 40 Hz)">
      <Real unit="rad/s" displayUnit="rpm" start="251.32741228718345"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="setpoint.run_up_start" valueReference="14" causality="parameter" variability="tunable"
      description="Start of the run-up from 0 to setpoint.speed [s]">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="setpoint.run_up_duration" valueReference="15" causality="parameter" variability="tunable"
      description="Duration of the linear run-up [s] (0: a step)">
      <Real unit="s" min="0" start="2"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="setpoint.coast_down_start" valueReference="16" causality="parameter" variability="tunable"
      description="Start of the linear coast-down to 0 [s] (the default is beyond any normal run)">
      <Real unit="s" start="1000000"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="setpoint.coast_down_duration" valueReference="17" causality="parameter" variability="tunable"
      description="Duration of the coast-down [s] (0: a step)">
      <Real unit="s" min="0" start="2"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="shaft.w_start" valueReference="18" causality="parameter" variability="fixed"
      description="Shaft speed at the start time [rad/s]">
      <Real unit="rad/s" displayUnit="rpm" start="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="solver.max_step" valueReference="19" causality="parameter" variability="fixed"
      description="Largest internal step of the fixed-step RK4 [s]; each communication step is split into equal steps no longer than this">
      <Real unit="s" min="1e-09" max="1" start="1e-05"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies="" dependenciesKind=""/>
      <Unknown index="3" dependencies="" dependenciesKind=""/>
      <Unknown index="4" dependencies="" dependenciesKind=""/>
      <Unknown index="5" dependencies="" dependenciesKind=""/>
      <Unknown index="6" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2" dependencies="18" dependenciesKind="dependent"/>
      <Unknown index="3" dependencies="" dependenciesKind=""/>
      <Unknown index="4" dependencies="9 11 13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="5" dependencies="8 9 11 13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="6" dependencies="13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
