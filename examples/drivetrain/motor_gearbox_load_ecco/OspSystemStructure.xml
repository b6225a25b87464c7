<?xml version="1.0" encoding="utf-8" ?>
<!-- The system of ../motor_gearbox_load/OspSystemStructure.xml (Motor.fmu -> GearTrain.fmu, coupling = 2,
     speed_torque -> Load.fmu) under libcosim's ECCO algorithm (energy-conservation-based co-simulation), which
     adapts the communication step from the energy residual of the power bonds. The bonds are the two flange
     pairs, each written as two VariableConnections with the same powerBond name and the causality of each variable:
       input:  motor shaft.w -> gearbox w_in, gearbox input_shaft.tau -> motor shaft.tau
       output: gearbox output_shaft.w -> load flange.w, load flange.tau -> gearbox T_out
     ECCO compares, per bond, the power each side computes from its own input and its new output
     (w_in * input_shaft.tau against shaft.tau * shaft.w) and scales the next step with a PI controller on that
     residual.
     Step bounds: MaximumStepSize 1e-3 s. GearTrain accepts up to 5.3 ms (a tenth of the period of the faster
     port-shaft mode, docs/MODEL.md section 14.7); the explicit exchange of the output flange with the Load's
     coupling damping d = 20 N.m.s/rad is stable while d h <= J_fo = 0.0202 kg.m2 (the same section), that is
     h <= 1e-3 s, the lower of the two bounds. ECCO takes no step back (it has no rollback), so the bound must hold
     for every step it may choose. MinimumStepSize 1e-5 s; start 1e-4 s (the fixed-step system's step).
     Tolerances: the residual of a step is an energy [J]; at the rig's 7 kW a 1e-4 s step moves 0.7 J through each
     bond. Build the FMUs first: cargo xtask fmu. examples/drivetrain/step_study.py runs it. -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <BaseStepSize>1e-4</BaseStepSize>
  <Algorithm>ecco</Algorithm>
  <Simulators>
    <Simulator name="motor" source="../../../target/fmu/Motor.fmu"/>
    <Simulator name="gearbox" source="../../../target/fmu/GearTrain.fmu">
      <InitialValues>
        <InitialValue variable="coupling"><Integer value="2"/></InitialValue>
      </InitialValues>
    </Simulator>
    <Simulator name="load" source="../../../target/fmu/Load.fmu"/>
  </Simulators>
  <Connections>
    <VariableConnection>
      <Variable simulator="gearbox" name="w_in" causality="input"/>
      <Variable simulator="motor" name="shaft.w" causality="output"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="motor" name="shaft.tau" causality="input"/>
      <Variable simulator="gearbox" name="input_shaft.tau" causality="output"/>
    </VariableConnection>
    <VariableConnection powerBond="output_flange">
      <Variable simulator="load" name="flange.w" causality="input"/>
      <Variable simulator="gearbox" name="output_shaft.w" causality="output"/>
    </VariableConnection>
    <VariableConnection powerBond="output_flange">
      <Variable simulator="gearbox" name="T_out" causality="input"/>
      <Variable simulator="load" name="flange.tau" causality="output"/>
    </VariableConnection>
  </Connections>
  <EccoConfiguration>
    <SafetyFactor>0.8</SafetyFactor>
    <StepSize>1e-4</StepSize>
    <MinimumStepSize>1e-5</MinimumStepSize>
    <MaximumStepSize>1e-3</MaximumStepSize>
    <MinimumChangeRate>0.2</MinimumChangeRate>
    <MaximumChangeRate>1.5</MaximumChangeRate>
    <ProportionalGain>0.2</ProportionalGain>
    <IntegralGain>0.15</IntegralGain>
    <RelativeTolerance>1e-4</RelativeTolerance>
    <AbsoluteTolerance>1e-2</AbsoluteTolerance>
  </EccoConfiguration>
</OspSystemStructure>
