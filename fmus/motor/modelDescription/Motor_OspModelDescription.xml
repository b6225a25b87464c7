<?xml version="1.0" encoding="utf-8" ?>
<!-- OSP-IS model description of Motor.fmu: one angular mechanical port (OSP-IS: a torque and an angular velocity of one
     flange). libcosim reads it from beside the FMU (or beside the OspSystemStructure.xml); the FMU carries a copy
     at its archive root. Sign convention: the torque is positive when the power torque * angular velocity flows
     from the motor side into the load side across the flange. -->
<OspModelDescription xmlns="https://open-simulation-platform.com/OspModelDescription/1.0.0" version="1.0">
  <UnitDefinitions>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2" A="0" K="0" mol="0" cd="0" rad="0" factor="1.0" offset="0.0"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit kg="0" m="0" s="-1" A="0" K="0" mol="0" cd="0" rad="1" factor="1.0" offset="0.0"/>
    </Unit>
  </UnitDefinitions>
  <VariableGroups>
    <AngularMechanicalPort name="shaft">
      <Torque name="shaft.torque">
        <Variable ref="shaft.tau" unit="N.m"/>
      </Torque>
      <AngularVelocity name="shaft.angular_velocity">
        <Variable ref="shaft.w" unit="rad/s"/>
      </AngularVelocity>
    </AngularMechanicalPort>
  </VariableGroups>
</OspModelDescription>
