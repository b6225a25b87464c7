<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="GearTrain"
  guid="{8c4e2a61-5b3f-4d9a-a7e0-3f6b1c9d2e54}"
  description="Torsional model of a two-stage spur + 4-planet gear train with a cracked tooth on I1 and flash-temperature mesh stiffness (Zhang, Li, Li 2024)"
  version="0.1.0"
  generationTool="GearTrain (hand-written model description)"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="GearTrain"
    canHandleVariableCommunicationStepSize="true"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"/>
  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
      <DisplayUnit name="um" factor="1000000"/>
    </Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="N/um" factor="1e-06"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" offset="-273.15"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="rad/s2"><BaseUnit rad="1" s="-2"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Torque"><Real quantity="Torque" unit="N.m"/></SimpleType>
    <SimpleType name="AngularVelocity"><Real quantity="AngularVelocity" unit="rad/s" displayUnit="rpm"/></SimpleType>
    <SimpleType name="AngularAcceleration"><Real quantity="AngularAcceleration" unit="rad/s2"/></SimpleType>
    <SimpleType name="Angle"><Real quantity="Angle" unit="rad" displayUnit="deg"/></SimpleType>
    <SimpleType name="Length"><Real quantity="Length" unit="m"/></SimpleType>
    <SimpleType name="Velocity"><Real quantity="Velocity" unit="m/s"/></SimpleType>
    <SimpleType name="Force"><Real quantity="Force" unit="N"/></SimpleType>
    <SimpleType name="Stiffness"><Real quantity="Stiffness" unit="N/m" displayUnit="N/um"/></SimpleType>
    <SimpleType name="ThermodynamicTemperature"><Real quantity="ThermodynamicTemperature" unit="K" displayUnit="degC"/></SimpleType>
    <SimpleType name="TemperatureDifference"><Real quantity="TemperatureDifference" unit="K"/></SimpleType>
    <SimpleType name="Frequency"><Real quantity="Frequency" unit="Hz"/></SimpleType>
    <SimpleType name="ContactState">
      <Enumeration>
        <Item name="back_side" value="-1" description="Teeth in contact on the back flank (x &lt; -b)"/>
        <Item name="separated" value="0" description="Inside the backlash: no contact (|x| &lt;= b)"/>
        <Item name="in_contact" value="1" description="Teeth in contact on the working flank (x &gt; b)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ExcitationInput">
      <Enumeration>
        <Item name="Omega" value="1" description="The input Omega sets Omega_I"/>
        <Item name="shaft_speed" value="2" description="The input w_in sets Omega_I = z_I1 w_in / omega_e"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="FrictionModel">
      <Enumeration>
        <Item name="benedict_kelley" value="1" description="Benedict-Kelley friction coefficient, clamped to [0, mu_max]"/>
        <Item name="constant" value="2" description="Constant friction coefficient"/>
        <Item name="off" value="3" description="No friction"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ThermalMode">
      <Enumeration>
        <Item name="M1" value="1" description="Thermal deformation mode M1: the temperature change is the flash temperature"/>
        <Item name="M2" value="2" description="Mode M2: the contact temperature minus the initial surface temperature"/>
        <Item name="M3" value="3" description="Mode M3: as M2 plus the base-circle deformation"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialisation, table rebuilds, parameter loading"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard (integrator failures)"/>
    <Category name="logStatusError" description="Calls that return fmi2Error (bad input, illegal call sequence)"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal"/>
    <Category name="logCalls" description="Every FMI function call"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.2" tolerance="1e-06" stepSize="0.0001"/>
  <ModelVariables>
    <ScalarVariable name="T_in" valueReference="1" causality="input" variability="continuous"
      description="Input torque on the high-speed pinion I1">
      <Real declaredType="Torque" unit="N.m" start="6.5"/>
    </ScalarVariable>
    <ScalarVariable name="T_out" valueReference="2" causality="input" variability="continuous"
      description="Output (load) torque on the planet carrier">
      <Real declaredType="Torque" unit="N.m" start="265"/>
    </ScalarVariable>
    <ScalarVariable name="Omega" valueReference="3" causality="input" variability="continuous"
      description="Dimensionless high-speed mesh excitation frequency Omega_I = omega_I / omega_e (used when excitation_input = Omega)">
      <Real unit="1" min="0" max="10" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="w_in" valueReference="4" causality="input" variability="continuous"
      description="Input shaft speed; drives the excitation when excitation_input = shaft_speed: Omega_I = z_I1 * w_in / omega_e">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="rpm" min="0" start="251.32741228718345"/>
    </ScalarVariable>
    <ScalarVariable name="crack.length" valueReference="5" causality="input" variability="discrete"
      description="Crack length q on one tooth of I1 (0 = healthy); a change rebuilds the mesh tables">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="crack.angle" valueReference="6" causality="input" variability="discrete"
      description="Crack angle nu to the tooth centre line on I1; a change rebuilds the mesh tables">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="0" max="1.5707963267948966" start="1.2217304763960306"/>
    </ScalarVariable>
    <ScalarVariable name="params_file" valueReference="1" causality="parameter" variability="fixed"
      description="Full parameter set (TOML or JSON; every key in documentation/index.html, the paper case commented in resources/paper_case.toml): a path, absolute or relative to the FMU resources; empty = the paper case">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="excitation_input" valueReference="1" causality="parameter" variability="fixed"
      description="Which input drives the excitation frequency: Omega (dimensionless) or shaft_speed (w_in)">
      <Enumeration declaredType="ExcitationInput" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="flash" valueReference="1" causality="parameter" variability="fixed"
      description="Flash-temperature stiffness switch: the thermal deformation of the tooth profile adds a stiffness in series">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="thermal_mode" valueReference="2" causality="parameter" variability="fixed"
      description="Thermal tooth-profile deformation mode">
      <Enumeration declaredType="ThermalMode" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="friction_model" valueReference="3" causality="parameter" variability="fixed"
      description="Tooth friction model">
      <Enumeration declaredType="FrictionModel" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio" valueReference="101" causality="parameter" variability="tunable"
      description="Mesh damping ratio xi of eq. (36); tunable: a change between steps takes effect at the next step">
      <Real unit="1" min="0" max="1" start="0.07"/>
    </ScalarVariable>
    <ScalarVariable name="backlash.I" valueReference="102" causality="parameter" variability="tunable"
      description="Half backlash b_I of stage I, also the length scale p of the dimensionless outputs dte_*; tunable (x and dx/dt stay continuous)">
      <Real declaredType="Length" unit="m" displayUnit="um" min="0" start="5e-06"/>
    </ScalarVariable>
    <ScalarVariable name="backlash.II" valueReference="103" causality="parameter" variability="tunable"
      description="Half backlash b_II of stage II">
      <Real declaredType="Length" unit="m" displayUnit="um" min="0" start="5e-06"/>
    </ScalarVariable>
    <ScalarVariable name="backlash.sp" valueReference="104" causality="parameter" variability="tunable"
      description="Half backlash of the sun-planet meshes">
      <Real declaredType="Length" unit="m" displayUnit="um" min="0" start="2e-06"/>
    </ScalarVariable>
    <ScalarVariable name="backlash.rp" valueReference="105" causality="parameter" variability="tunable"
      description="Half backlash of the ring-planet meshes">
      <Real declaredType="Length" unit="m" displayUnit="um" min="0" start="2e-06"/>
    </ScalarVariable>
    <ScalarVariable name="te_amplitude.I" valueReference="106" causality="parameter" variability="tunable"
      description="Static transmission error amplitude e_amp of stage I, eq. (35)">
      <Real declaredType="Length" unit="m" displayUnit="um" min="0" start="2e-06"/>
    </ScalarVariable>
    <ScalarVariable name="te_amplitude.II" valueReference="109" causality="parameter" variability="tunable"
      description="Static transmission error amplitude of stage II, eq. (35)">
      <Real declaredType="Length" unit="m" displayUnit="um" min="0" start="2e-06"/>
    </ScalarVariable>
    <ScalarVariable name="te_amplitude.sp" valueReference="110" causality="parameter" variability="tunable"
      description="Static transmission error amplitude of the sun-planet meshes, eq. (35)">
      <Real declaredType="Length" unit="m" displayUnit="um" min="0" start="2e-06"/>
    </ScalarVariable>
    <ScalarVariable name="te_amplitude.rp" valueReference="111" causality="parameter" variability="tunable"
      description="Static transmission error amplitude of the ring-planet meshes, eq. (35)">
      <Real declaredType="Length" unit="m" displayUnit="um" min="0" start="2e-06"/>
    </ScalarVariable>
    <ScalarVariable name="friction.mu_constant" valueReference="112" causality="parameter" variability="tunable"
      description="Friction coefficient used when friction_model = constant; tunable: a change rebuilds the mesh tables (mu enters the flash temperature and the flash stiffness)">
      <Real unit="1" min="0" max="1" start="0.06"/>
    </ScalarVariable>
    <ScalarVariable name="solver.rtol" valueReference="107" causality="parameter" variability="tunable"
      description="Relative tolerance of the internal Dormand-Prince integrator; 0 = take it from fmi2SetupExperiment (default 1e-6)">
      <Real unit="1" min="0" max="0.1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.atol" valueReference="108" causality="parameter" variability="tunable"
      description="Absolute tolerance of the internal integrator on the dimensionless state">
      <Real unit="1" min="0" max="0.1" start="1e-09"/>
    </ScalarVariable>
    <ScalarVariable name="solver.max_steps" valueReference="4" causality="parameter" variability="tunable"
      description="Maximum number of internal integrator steps in one fmi2DoStep; exceeding it returns fmi2Discard">
      <Integer min="1" start="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="x_I" valueReference="1000" causality="output" variability="continuous"
      description="Relative mesh displacement x_I along the line of action (positive = compression) [stage I (I1-I2)]">
      <Real declaredType="Length" unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="x_II" valueReference="1001" causality="output" variability="continuous"
      description="Relative mesh displacement x_II along the line of action (positive = compression) [stage II (II1-II2)]">
      <Real declaredType="Length" unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="x_sp1" valueReference="1002" causality="output" variability="continuous"
      description="Relative mesh displacement x_sp1 along the line of action (positive = compression) [sun-planet 1]">
      <Real declaredType="Length" unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="x_sp2" valueReference="1003" causality="output" variability="continuous"
      description="Relative mesh displacement x_sp2 along the line of action (positive = compression) [sun-planet 2]">
      <Real declaredType="Length" unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="x_sp3" valueReference="1004" causality="output" variability="continuous"
      description="Relative mesh displacement x_sp3 along the line of action (positive = compression) [sun-planet 3]">
      <Real declaredType="Length" unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="x_sp4" valueReference="1005" causality="output" variability="continuous"
      description="Relative mesh displacement x_sp4 along the line of action (positive = compression) [sun-planet 4]">
      <Real declaredType="Length" unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="x_rp1" valueReference="1006" causality="output" variability="continuous"
      description="Relative mesh displacement x_rp1 along the line of action (positive = compression) [ring-planet 1]">
      <Real declaredType="Length" unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="x_rp2" valueReference="1007" causality="output" variability="continuous"
      description="Relative mesh displacement x_rp2 along the line of action (positive = compression) [ring-planet 2]">
      <Real declaredType="Length" unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="x_rp3" valueReference="1008" causality="output" variability="continuous"
      description="Relative mesh displacement x_rp3 along the line of action (positive = compression) [ring-planet 3]">
      <Real declaredType="Length" unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="x_rp4" valueReference="1009" causality="output" variability="continuous"
      description="Relative mesh displacement x_rp4 along the line of action (positive = compression) [ring-planet 4]">
      <Real declaredType="Length" unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="xdot_I" valueReference="1010" causality="output" variability="continuous"
      description="Relative mesh velocity dx_I/dt [stage I (I1-I2)]">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="xdot_II" valueReference="1011" causality="output" variability="continuous"
      description="Relative mesh velocity dx_II/dt [stage II (II1-II2)]">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="xdot_sp1" valueReference="1012" causality="output" variability="continuous"
      description="Relative mesh velocity dx_sp1/dt [sun-planet 1]">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="xdot_sp2" valueReference="1013" causality="output" variability="continuous"
      description="Relative mesh velocity dx_sp2/dt [sun-planet 2]">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="xdot_sp3" valueReference="1014" causality="output" variability="continuous"
      description="Relative mesh velocity dx_sp3/dt [sun-planet 3]">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="xdot_sp4" valueReference="1015" causality="output" variability="continuous"
      description="Relative mesh velocity dx_sp4/dt [sun-planet 4]">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="xdot_rp1" valueReference="1016" causality="output" variability="continuous"
      description="Relative mesh velocity dx_rp1/dt [ring-planet 1]">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="xdot_rp2" valueReference="1017" causality="output" variability="continuous"
      description="Relative mesh velocity dx_rp2/dt [ring-planet 2]">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="xdot_rp3" valueReference="1018" causality="output" variability="continuous"
      description="Relative mesh velocity dx_rp3/dt [ring-planet 3]">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="xdot_rp4" valueReference="1019" causality="output" variability="continuous"
      description="Relative mesh velocity dx_rp4/dt [ring-planet 4]">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="dte_I" valueReference="1020" causality="output" variability="continuous"
      description="Dimensionless dynamic transmission error u_I = x_I / p of mesh I (p = b_I; the quantity of the paper's bifurcation diagrams) [stage I (I1-I2)]">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="dte_II" valueReference="1021" causality="output" variability="continuous"
      description="Dimensionless dynamic transmission error u_II = x_II / p of mesh II (p = b_I; the quantity of the paper's bifurcation diagrams) [stage II (II1-II2)]">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="dte_sp1" valueReference="1022" causality="output" variability="continuous"
      description="Dimensionless dynamic transmission error u_sp1 = x_sp1 / p of mesh sp1 (p = b_I; the quantity of the paper's bifurcation diagrams) [sun-planet 1]">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="dte_sp2" valueReference="1023" causality="output" variability="continuous"
      description="Dimensionless dynamic transmission error u_sp2 = x_sp2 / p of mesh sp2 (p = b_I; the quantity of the paper's bifurcation diagrams) [sun-planet 2]">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="dte_sp3" valueReference="1024" causality="output" variability="continuous"
      description="Dimensionless dynamic transmission error u_sp3 = x_sp3 / p of mesh sp3 (p = b_I; the quantity of the paper's bifurcation diagrams) [sun-planet 3]">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="dte_sp4" valueReference="1025" causality="output" variability="continuous"
      description="Dimensionless dynamic transmission error u_sp4 = x_sp4 / p of mesh sp4 (p = b_I; the quantity of the paper's bifurcation diagrams) [sun-planet 4]">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="dte_rp1" valueReference="1026" causality="output" variability="continuous"
      description="Dimensionless dynamic transmission error u_rp1 = x_rp1 / p of mesh rp1 (p = b_I; the quantity of the paper's bifurcation diagrams) [ring-planet 1]">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="dte_rp2" valueReference="1027" causality="output" variability="continuous"
      description="Dimensionless dynamic transmission error u_rp2 = x_rp2 / p of mesh rp2 (p = b_I; the quantity of the paper's bifurcation diagrams) [ring-planet 2]">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="dte_rp3" valueReference="1028" causality="output" variability="continuous"
      description="Dimensionless dynamic transmission error u_rp3 = x_rp3 / p of mesh rp3 (p = b_I; the quantity of the paper's bifurcation diagrams) [ring-planet 3]">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="dte_rp4" valueReference="1029" causality="output" variability="continuous"
      description="Dimensionless dynamic transmission error u_rp4 = x_rp4 / p of mesh rp4 (p = b_I; the quantity of the paper's bifurcation diagrams) [ring-planet 4]">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="F_I" valueReference="1030" causality="output" variability="continuous"
      description="Mesh force F_I = c_I dx/dt + k_I f(x_I) [stage I (I1-I2)]">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_II" valueReference="1031" causality="output" variability="continuous"
      description="Mesh force F_II = c_II dx/dt + k_II f(x_II) [stage II (II1-II2)]">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_sp1" valueReference="1032" causality="output" variability="continuous"
      description="Mesh force F_sp1 = c_sp1 dx/dt + k_sp1 f(x_sp1) [sun-planet 1]">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_sp2" valueReference="1033" causality="output" variability="continuous"
      description="Mesh force F_sp2 = c_sp2 dx/dt + k_sp2 f(x_sp2) [sun-planet 2]">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_sp3" valueReference="1034" causality="output" variability="continuous"
      description="Mesh force F_sp3 = c_sp3 dx/dt + k_sp3 f(x_sp3) [sun-planet 3]">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_sp4" valueReference="1035" causality="output" variability="continuous"
      description="Mesh force F_sp4 = c_sp4 dx/dt + k_sp4 f(x_sp4) [sun-planet 4]">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_rp1" valueReference="1036" causality="output" variability="continuous"
      description="Mesh force F_rp1 = c_rp1 dx/dt + k_rp1 f(x_rp1) [ring-planet 1]">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_rp2" valueReference="1037" causality="output" variability="continuous"
      description="Mesh force F_rp2 = c_rp2 dx/dt + k_rp2 f(x_rp2) [ring-planet 2]">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_rp3" valueReference="1038" causality="output" variability="continuous"
      description="Mesh force F_rp3 = c_rp3 dx/dt + k_rp3 f(x_rp3) [ring-planet 3]">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_rp4" valueReference="1039" causality="output" variability="continuous"
      description="Mesh force F_rp4 = c_rp4 dx/dt + k_rp4 f(x_rp4) [ring-planet 4]">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_friction_I" valueReference="1040" causality="output" variability="continuous"
      description="Tooth friction force lambda_I mu_I F_I [stage I (I1-I2)]">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_friction_II" valueReference="1041" causality="output" variability="continuous"
      description="Tooth friction force lambda_II mu_II F_II [stage II (II1-II2)]">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_friction_sp1" valueReference="1042" causality="output" variability="continuous"
      description="Tooth friction force lambda_sp1 mu_sp1 F_sp1 [sun-planet 1]">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_friction_sp2" valueReference="1043" causality="output" variability="continuous"
      description="Tooth friction force lambda_sp2 mu_sp2 F_sp2 [sun-planet 2]">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_friction_sp3" valueReference="1044" causality="output" variability="continuous"
      description="Tooth friction force lambda_sp3 mu_sp3 F_sp3 [sun-planet 3]">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_friction_sp4" valueReference="1045" causality="output" variability="continuous"
      description="Tooth friction force lambda_sp4 mu_sp4 F_sp4 [sun-planet 4]">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_friction_rp1" valueReference="1046" causality="output" variability="continuous"
      description="Tooth friction force lambda_rp1 mu_rp1 F_rp1 [ring-planet 1]">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_friction_rp2" valueReference="1047" causality="output" variability="continuous"
      description="Tooth friction force lambda_rp2 mu_rp2 F_rp2 [ring-planet 2]">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_friction_rp3" valueReference="1048" causality="output" variability="continuous"
      description="Tooth friction force lambda_rp3 mu_rp3 F_rp3 [ring-planet 3]">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_friction_rp4" valueReference="1049" causality="output" variability="continuous"
      description="Tooth friction force lambda_rp4 mu_rp4 F_rp4 [ring-planet 4]">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="k_I" valueReference="1050" causality="output" variability="continuous"
      description="Resultant mesh stiffness k_sum of mesh I [stage I (I1-I2)]">
      <Real declaredType="Stiffness" unit="N/m" displayUnit="N/um" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_II" valueReference="1051" causality="output" variability="continuous"
      description="Resultant mesh stiffness k_sum of mesh II [stage II (II1-II2)]">
      <Real declaredType="Stiffness" unit="N/m" displayUnit="N/um" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sp1" valueReference="1052" causality="output" variability="continuous"
      description="Resultant mesh stiffness k_sum of mesh sp1 [sun-planet 1]">
      <Real declaredType="Stiffness" unit="N/m" displayUnit="N/um" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sp2" valueReference="1053" causality="output" variability="continuous"
      description="Resultant mesh stiffness k_sum of mesh sp2 [sun-planet 2]">
      <Real declaredType="Stiffness" unit="N/m" displayUnit="N/um" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sp3" valueReference="1054" causality="output" variability="continuous"
      description="Resultant mesh stiffness k_sum of mesh sp3 [sun-planet 3]">
      <Real declaredType="Stiffness" unit="N/m" displayUnit="N/um" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sp4" valueReference="1055" causality="output" variability="continuous"
      description="Resultant mesh stiffness k_sum of mesh sp4 [sun-planet 4]">
      <Real declaredType="Stiffness" unit="N/m" displayUnit="N/um" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_rp1" valueReference="1056" causality="output" variability="continuous"
      description="Resultant mesh stiffness k_sum of mesh rp1 [ring-planet 1]">
      <Real declaredType="Stiffness" unit="N/m" displayUnit="N/um" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_rp2" valueReference="1057" causality="output" variability="continuous"
      description="Resultant mesh stiffness k_sum of mesh rp2 [ring-planet 2]">
      <Real declaredType="Stiffness" unit="N/m" displayUnit="N/um" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_rp3" valueReference="1058" causality="output" variability="continuous"
      description="Resultant mesh stiffness k_sum of mesh rp3 [ring-planet 3]">
      <Real declaredType="Stiffness" unit="N/m" displayUnit="N/um" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_rp4" valueReference="1059" causality="output" variability="continuous"
      description="Resultant mesh stiffness k_sum of mesh rp4 [ring-planet 4]">
      <Real declaredType="Stiffness" unit="N/m" displayUnit="N/um" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_I" valueReference="1060" causality="output" variability="continuous"
      description="Friction coefficient mu of mesh I [stage I (I1-I2)]">
      <Real unit="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_II" valueReference="1061" causality="output" variability="continuous"
      description="Friction coefficient mu of mesh II [stage II (II1-II2)]">
      <Real unit="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_sp1" valueReference="1062" causality="output" variability="continuous"
      description="Friction coefficient mu of mesh sp1 [sun-planet 1]">
      <Real unit="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_sp2" valueReference="1063" causality="output" variability="continuous"
      description="Friction coefficient mu of mesh sp2 [sun-planet 2]">
      <Real unit="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_sp3" valueReference="1064" causality="output" variability="continuous"
      description="Friction coefficient mu of mesh sp3 [sun-planet 3]">
      <Real unit="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_sp4" valueReference="1065" causality="output" variability="continuous"
      description="Friction coefficient mu of mesh sp4 [sun-planet 4]">
      <Real unit="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_rp1" valueReference="1066" causality="output" variability="continuous"
      description="Friction coefficient mu of mesh rp1 [ring-planet 1]">
      <Real unit="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_rp2" valueReference="1067" causality="output" variability="continuous"
      description="Friction coefficient mu of mesh rp2 [ring-planet 2]">
      <Real unit="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_rp3" valueReference="1068" causality="output" variability="continuous"
      description="Friction coefficient mu of mesh rp3 [ring-planet 3]">
      <Real unit="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_rp4" valueReference="1069" causality="output" variability="continuous"
      description="Friction coefficient mu of mesh rp4 [ring-planet 4]">
      <Real unit="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_flash_I" valueReference="1070" causality="output" variability="continuous"
      description="Flash temperature rise of mesh I [stage I (I1-I2)]">
      <Real declaredType="TemperatureDifference" unit="K" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_flash_II" valueReference="1071" causality="output" variability="continuous"
      description="Flash temperature rise of mesh II [stage II (II1-II2)]">
      <Real declaredType="TemperatureDifference" unit="K" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_flash_sp1" valueReference="1072" causality="output" variability="continuous"
      description="Flash temperature rise of mesh sp1 [sun-planet 1]">
      <Real declaredType="TemperatureDifference" unit="K" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_flash_sp2" valueReference="1073" causality="output" variability="continuous"
      description="Flash temperature rise of mesh sp2 [sun-planet 2]">
      <Real declaredType="TemperatureDifference" unit="K" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_flash_sp3" valueReference="1074" causality="output" variability="continuous"
      description="Flash temperature rise of mesh sp3 [sun-planet 3]">
      <Real declaredType="TemperatureDifference" unit="K" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_flash_sp4" valueReference="1075" causality="output" variability="continuous"
      description="Flash temperature rise of mesh sp4 [sun-planet 4]">
      <Real declaredType="TemperatureDifference" unit="K" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_flash_rp1" valueReference="1076" causality="output" variability="continuous"
      description="Flash temperature rise of mesh rp1 [ring-planet 1]">
      <Real declaredType="TemperatureDifference" unit="K" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_flash_rp2" valueReference="1077" causality="output" variability="continuous"
      description="Flash temperature rise of mesh rp2 [ring-planet 2]">
      <Real declaredType="TemperatureDifference" unit="K" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_flash_rp3" valueReference="1078" causality="output" variability="continuous"
      description="Flash temperature rise of mesh rp3 [ring-planet 3]">
      <Real declaredType="TemperatureDifference" unit="K" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_flash_rp4" valueReference="1079" causality="output" variability="continuous"
      description="Flash temperature rise of mesh rp4 [ring-planet 4]">
      <Real declaredType="TemperatureDifference" unit="K" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_contact_I" valueReference="1080" causality="output" variability="continuous"
      description="Contact temperature (bulk + flash) of mesh I [stage I (I1-I2)]">
      <Real declaredType="ThermodynamicTemperature" unit="K" displayUnit="degC" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_contact_II" valueReference="1081" causality="output" variability="continuous"
      description="Contact temperature (bulk + flash) of mesh II [stage II (II1-II2)]">
      <Real declaredType="ThermodynamicTemperature" unit="K" displayUnit="degC" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_contact_sp1" valueReference="1082" causality="output" variability="continuous"
      description="Contact temperature (bulk + flash) of mesh sp1 [sun-planet 1]">
      <Real declaredType="ThermodynamicTemperature" unit="K" displayUnit="degC" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_contact_sp2" valueReference="1083" causality="output" variability="continuous"
      description="Contact temperature (bulk + flash) of mesh sp2 [sun-planet 2]">
      <Real declaredType="ThermodynamicTemperature" unit="K" displayUnit="degC" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_contact_sp3" valueReference="1084" causality="output" variability="continuous"
      description="Contact temperature (bulk + flash) of mesh sp3 [sun-planet 3]">
      <Real declaredType="ThermodynamicTemperature" unit="K" displayUnit="degC" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_contact_sp4" valueReference="1085" causality="output" variability="continuous"
      description="Contact temperature (bulk + flash) of mesh sp4 [sun-planet 4]">
      <Real declaredType="ThermodynamicTemperature" unit="K" displayUnit="degC" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_contact_rp1" valueReference="1086" causality="output" variability="continuous"
      description="Contact temperature (bulk + flash) of mesh rp1 [ring-planet 1]">
      <Real declaredType="ThermodynamicTemperature" unit="K" displayUnit="degC" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_contact_rp2" valueReference="1087" causality="output" variability="continuous"
      description="Contact temperature (bulk + flash) of mesh rp2 [ring-planet 2]">
      <Real declaredType="ThermodynamicTemperature" unit="K" displayUnit="degC" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_contact_rp3" valueReference="1088" causality="output" variability="continuous"
      description="Contact temperature (bulk + flash) of mesh rp3 [ring-planet 3]">
      <Real declaredType="ThermodynamicTemperature" unit="K" displayUnit="degC" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_contact_rp4" valueReference="1089" causality="output" variability="continuous"
      description="Contact temperature (bulk + flash) of mesh rp4 [ring-planet 4]">
      <Real declaredType="ThermodynamicTemperature" unit="K" displayUnit="degC" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="contact_I" valueReference="1100" causality="output" variability="discrete"
      description="Contact state of mesh I [stage I (I1-I2)]">
      <Enumeration declaredType="ContactState"/>
    </ScalarVariable>
    <ScalarVariable name="contact_II" valueReference="1101" causality="output" variability="discrete"
      description="Contact state of mesh II [stage II (II1-II2)]">
      <Enumeration declaredType="ContactState"/>
    </ScalarVariable>
    <ScalarVariable name="contact_sp1" valueReference="1102" causality="output" variability="discrete"
      description="Contact state of mesh sp1 [sun-planet 1]">
      <Enumeration declaredType="ContactState"/>
    </ScalarVariable>
    <ScalarVariable name="contact_sp2" valueReference="1103" causality="output" variability="discrete"
      description="Contact state of mesh sp2 [sun-planet 2]">
      <Enumeration declaredType="ContactState"/>
    </ScalarVariable>
    <ScalarVariable name="contact_sp3" valueReference="1104" causality="output" variability="discrete"
      description="Contact state of mesh sp3 [sun-planet 3]">
      <Enumeration declaredType="ContactState"/>
    </ScalarVariable>
    <ScalarVariable name="contact_sp4" valueReference="1105" causality="output" variability="discrete"
      description="Contact state of mesh sp4 [sun-planet 4]">
      <Enumeration declaredType="ContactState"/>
    </ScalarVariable>
    <ScalarVariable name="contact_rp1" valueReference="1106" causality="output" variability="discrete"
      description="Contact state of mesh rp1 [ring-planet 1]">
      <Enumeration declaredType="ContactState"/>
    </ScalarVariable>
    <ScalarVariable name="contact_rp2" valueReference="1107" causality="output" variability="discrete"
      description="Contact state of mesh rp2 [ring-planet 2]">
      <Enumeration declaredType="ContactState"/>
    </ScalarVariable>
    <ScalarVariable name="contact_rp3" valueReference="1108" causality="output" variability="discrete"
      description="Contact state of mesh rp3 [ring-planet 3]">
      <Enumeration declaredType="ContactState"/>
    </ScalarVariable>
    <ScalarVariable name="contact_rp4" valueReference="1109" causality="output" variability="discrete"
      description="Contact state of mesh rp4 [ring-planet 4]">
      <Enumeration declaredType="ContactState"/>
    </ScalarVariable>
    <ScalarVariable name="omega_e" valueReference="1200" causality="output" variability="discrete"
      description="Reference frequency omega_e = sqrt(k_avg,I / m_a1) of the current tables (tau = omega_e t)">
      <Real declaredType="AngularVelocity" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="Omega_I" valueReference="1201" causality="output" variability="continuous"
      description="Dimensionless excitation frequency in use (from Omega or w_in)">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="f_mesh.I" valueReference="1202" causality="output" variability="continuous"
      description="Stage I mesh frequency">
      <Real declaredType="Frequency" unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_mesh.II" valueReference="1203" causality="output" variability="continuous"
      description="Stage II mesh frequency">
      <Real declaredType="Frequency" unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_mesh.planetary" valueReference="1204" causality="output" variability="continuous"
      description="Planetary mesh frequency (sun-planet and ring-planet, carrier frame)">
      <Real declaredType="Frequency" unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="tau" valueReference="1205" causality="output" variability="continuous"
      description="Dimensionless time tau integrated so far">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="alpha.I1" valueReference="1210" causality="output" variability="continuous"
      description="Angular acceleration of the pinion I1">
      <Real declaredType="AngularAcceleration" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="alpha.I2" valueReference="1211" causality="output" variability="continuous"
      description="Angular acceleration of the gear I2 and pinion II1 (one shaft)">
      <Real declaredType="AngularAcceleration" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="alpha.II2" valueReference="1212" causality="output" variability="continuous"
      description="Angular acceleration of the gear II2 and sun (one shaft)">
      <Real declaredType="AngularAcceleration" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="alpha.carrier" valueReference="1213" causality="output" variability="continuous"
      description="Angular acceleration of the planet carrier">
      <Real declaredType="AngularAcceleration" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="alpha.p1" valueReference="1214" causality="output" variability="continuous"
      description="Angular acceleration of the planet 1">
      <Real declaredType="AngularAcceleration" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="alpha.p2" valueReference="1215" causality="output" variability="continuous"
      description="Angular acceleration of the planet 2">
      <Real declaredType="AngularAcceleration" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="alpha.p3" valueReference="1216" causality="output" variability="continuous"
      description="Angular acceleration of the planet 3">
      <Real declaredType="AngularAcceleration" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="alpha.p4" valueReference="1217" causality="output" variability="continuous"
      description="Angular acceleration of the planet 4">
      <Real declaredType="AngularAcceleration" unit="rad/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
