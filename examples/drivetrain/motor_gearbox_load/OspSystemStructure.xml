<?xml version="1.0" encoding="utf-8" ?>
<!-- Motor.fmu -> GearTrain.fmu (coupling = 2, speed_torque) -> Load.fmu, the paper's rig as a drive train, bonded by
     the OSP angular mechanical ports: the motor's shaft speed drives the gearbox input flange (w_in), the gearbox's
     reaction torque input_shaft.tau loads the motor (shaft.tau); the gearbox output speed output_shaft.w drives the
     load (flange.w), the load's coupling torque flange.tau loads the gearbox output (T_out). The motor runs up from
     standstill to 40 Hz in 2 s and holds it; the load takes T0 + c w^2 = 265 N.m at the output speed of motor 40 Hz
     (Load defaults, coupling damping 20 N.m.s/rad: GearTrain's output flange carries the coupling hub, docs/MODEL.md
     section 14.7). run.py sets the run-up duration and crack.length. Build the FMUs first: cargo xtask fmu (the OSP
     model descriptions are written beside them). -->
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
