<?xml version="1.0" encoding="utf-8" ?>
<!-- OSP-IS 1.0 description of the GearTrain FMU: its two angular mechanical ports in the causality of
     coupling = speed_torque (model documentation §14.4, in documentation/index.html). At the input flange the neighbour (a speed-controlled motor) sets
     the angular velocity w_in and reads the reaction torque input_shaft.tau; at the output flange the neighbour (the
     load) sets the torque T_out and reads the angular velocity output_shaft.w. Power into the gearbox at the input
     and out of it at the output is positive. -->
<OspModelDescription xmlns="https://open-simulation-platform.com/OspModelDescription/1.0.0" version="1.0">
  <UnitDefinitions>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2" A="0" K="0" mol="0" cd="0" rad="0" factor="1.0" offset="0.0"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit kg="0" m="0" s="-1" A="0" K="0" mol="0" cd="0" rad="1" factor="1.0" offset="0.0"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit kg="0" m="0" s="0" A="0" K="0" mol="0" cd="0" rad="1" factor="1.0" offset="0.0"/>
    </Unit>
  </UnitDefinitions>
  <VariableGroups>
    <AngularMechanicalPort name="input_flange">
      <Torque name="input_torque">
        <Variable ref="input_shaft.tau" unit="N.m"/>
      </Torque>
      <AngularVelocity name="input_speed">
        <Variable ref="w_in" unit="rad/s"/>
      </AngularVelocity>
    </AngularMechanicalPort>
    <AngularMechanicalPort name="output_flange">
      <Torque name="output_torque">
        <Variable ref="T_out" unit="N.m"/>
      </Torque>
      <AngularVelocity name="output_speed">
        <Variable ref="output_shaft.w" unit="rad/s"/>
      </AngularVelocity>
    </AngularMechanicalPort>
    <AngularDisplacement name="input_angle">
      <Variable ref="input_shaft.phi" unit="rad"/>
    </AngularDisplacement>
    <AngularDisplacement name="output_angle">
      <Variable ref="output_shaft.phi" unit="rad"/>
    </AngularDisplacement>
  </VariableGroups>
</OspModelDescription>
