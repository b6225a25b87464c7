<?xml version="1.0" encoding="utf-8" ?>
<!-- Motor.fmu -> GearTrain.fmu (coupling = 2, speed_torque) -> Load.fmu, the paper's rig as a drive train, bonded by
     the OSP angular mechanical ports: the motor's shaft speed drives the gearbox input flange (w_in), the gearbox's
     reaction torque input_shaft.tau loads the motor (shaft.tau); the gearbox output speed output_shaft.w drives the
     load (flange.w), the load's coupling torque flange.tau loads the gearbox output (T_out). The motor runs up to
     40 Hz in 2 s and holds it; the load takes T0 + c w^2 = 265 N.m at the output speed of motor 40 Hz (Load
     defaults) through its coupling, whose damping is lowered from 20 to 0.5 N.m.s/rad: the gearbox's output flange
     (J_f = 3.1e-5 kg.m2) takes T_out as an input, and a damping d with d h / J_f >> 1 over the step h makes the
     exchange unstable (measured: the default 20 diverges in 1 ms at h = 1e-4 s). run.py sets crack.length for the cracked case. Build the FMUs first: cargo xtask fmu (the OSP model
     descriptions are written beside them). -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <BaseStepSize>1e-4</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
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
    <VariableGroupConnection>
      <VariableGroup simulator="motor" name="shaft"/>
      <VariableGroup simulator="gearbox" name="input_flange"/>
    </VariableGroupConnection>
    <VariableGroupConnection>
      <VariableGroup simulator="gearbox" name="output_flange"/>
      <VariableGroup simulator="load" name="flange"/>
    </VariableGroupConnection>
  </Connections>
</OspSystemStructure>
