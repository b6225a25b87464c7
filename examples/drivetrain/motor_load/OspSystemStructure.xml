<?xml version="1.0" encoding="utf-8" ?>
<!-- Motor.fmu driving Load.fmu directly (no gearbox), bonded by their OSP angular mechanical ports: the motor's
     shaft speed drives the load's flange, the load's coupling torque loads the motor's shaft. The load is scaled to
     the motor side of the paper's rig: J = 0.056 kg.m2 (the gearbox input inertia J_I1) and
     T0 + c w^2 = 0.65 + 9.2613e-5 * 251.327^2 = 6.5 N.m at motor 40 Hz (the paper's input torque).
     Build the FMUs first: cargo xtask fmu (the OSP model descriptions are written beside them). -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <BaseStepSize>1e-4</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="motor" source="../../../target/fmu/Motor.fmu">
      <InitialValues>
        <InitialValue variable="setpoint.run_up_duration"><Real value="1.0"/></InitialValue>
      </InitialValues>
    </Simulator>
    <Simulator name="load" source="../../../target/fmu/Load.fmu">
      <InitialValues>
        <InitialValue variable="load.J"><Real value="0.056"/></InitialValue>
        <InitialValue variable="load.T0"><Real value="0.65"/></InitialValue>
        <InitialValue variable="load.c"><Real value="9.2613e-5"/></InitialValue>
      </InitialValues>
    </Simulator>
  </Simulators>
  <Connections>
    <VariableGroupConnection>
      <VariableGroup simulator="motor" name="shaft"/>
      <VariableGroup simulator="load" name="flange"/>
    </VariableGroupConnection>
  </Connections>
</OspSystemStructure>
