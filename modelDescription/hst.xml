<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="hst" guid="{4b3cf738-00f5-d56e-ff9e-a8806510a48c}" description="Hydrostatic transmission: variable pump 10.55 cm3/rev, motor 10.55 cm3/rev with a flywheel, boost pump with relief, four check valves, cross-port relief" generationTool="eha 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="6">
  <ModelExchange modelIdentifier="hst" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="hst" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/K">
      <BaseUnit K="-1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
    </Unit>
    <Unit name="K/J">
      <BaseUnit kg="-1" m="-2" s="2" K="1"/>
    </Unit>
    <Unit name="K/W">
      <BaseUnit kg="-1" m="-2" s="3" K="1"/>
    </Unit>
    <Unit name="K/s">
      <BaseUnit s="-1" K="1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.m.s2/rad2">
      <BaseUnit kg="1" m="2" rad="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="Pa/s">
      <BaseUnit kg="1" m="-1" s="-3"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m2/s">
      <BaseUnit m="2" s="-1"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
    </Unit>
    <Unit name="m3/(s.Pa)">
      <BaseUnit kg="-1" m="4" s="1"/>
    </Unit>
    <Unit name="m3/(s.Pa.rad/s)">
      <BaseUnit kg="-1" m="4" s="2" rad="-1"/>
    </Unit>
    <Unit name="m3/(s.Pa0.5)">
    </Unit>
    <Unit name="m3/rad">
      <BaseUnit m="3" rad="-1"/>
    </Unit>
    <Unit name="m3/rev">
      <BaseUnit m="3" rad="-1" factor="0.15915494309189535"/>
    </Unit>
    <Unit name="m3/s">
      <BaseUnit m="3" s="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="warnings: values out of range, unusual conditions"/>
    <Category name="logStatusError" description="errors: rejected values, wrong call order, solver failures"/>
    <Category name="logStatusFatal" description="fatal errors: internal failures that end the instance"/>
    <Category name="logCalls" description="every FMI function call with its arguments"/>
    <Category name="logSolver" description="integrator statistics after every communication step"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-6" stepSize="0.001"/>
  <VendorAnnotations>
    <Tool name="eha">
      <Annotations>
        <Effect name="pump.leak_laminar" switch="pump.leak_laminar.enabled" magnitude="pump.leak_laminar.K" fit="pump.leak_laminar.K"/>
        <Effect name="pump.leak_laminar_mu" switch="pump.leak_laminar_mu.enabled" magnitude="pump.leak_laminar_mu.K_mu" fit="pump.leak_laminar_mu.K_mu"/>
        <Effect name="pump.leak_turbulent" switch="pump.leak_turbulent.enabled" magnitude="pump.leak_turbulent.K_t" fit="pump.leak_turbulent.K_t"/>
        <Effect name="pump.leak_speed" switch="pump.leak_speed.enabled" magnitude="pump.leak_speed.C" fit="pump.leak_speed.C"/>
        <Effect name="pump.leak_regression" switch="pump.leak_regression.enabled" magnitude="pump.leak_regression.alpha0" fit="pump.leak_regression.alpha0 pump.leak_regression.beta1 pump.leak_regression.beta2 pump.leak_regression.beta3"/>
        <Effect name="pump.leak_motoring" switch="pump.leak_motoring.enabled" magnitude="pump.leak_motoring.K_m" fit="pump.leak_motoring.K_m"/>
        <Effect name="pump.torque_viscous" switch="pump.torque_viscous.enabled" magnitude="pump.torque_viscous.B" fit="pump.torque_viscous.B"/>
        <Effect name="pump.torque_viscous_mu" switch="pump.torque_viscous_mu.enabled" magnitude="pump.torque_viscous_mu.K_v" fit="pump.torque_viscous_mu.K_v"/>
        <Effect name="pump.torque_coulomb" switch="pump.torque_coulomb.enabled" magnitude="pump.torque_coulomb.T_c" fit="pump.torque_coulomb.T_c"/>
        <Effect name="pump.torque_stribeck" switch="pump.torque_stribeck.enabled" magnitude="pump.torque_stribeck.T_s" fit="pump.torque_stribeck.T_s pump.torque_stribeck.w_s"/>
        <Effect name="pump.torque_pressure" switch="pump.torque_pressure.enabled" magnitude="pump.torque_pressure.c_p" fit="pump.torque_pressure.c_p"/>
        <Effect name="pump.torque_pressure_abs" switch="pump.torque_pressure_abs.enabled" magnitude="pump.torque_pressure_abs.K_m" fit="pump.torque_pressure_abs.K_m"/>
        <Effect name="pump.torque_hydrodynamic" switch="pump.torque_hydrodynamic.enabled" magnitude="pump.torque_hydrodynamic.K_h" fit="pump.torque_hydrodynamic.K_h"/>
        <Effect name="pump.leak_table" switch="pump.leak_table.enabled" magnitude="pump.leak_table.K" fit="pump.leak_table.K pump.leak_table.s0 pump.leak_table.s1 pump.leak_table.s2 pump.leak_table.s3 pump.leak_table.s4 pump.leak_table.s5 pump.leak_table.s6 pump.leak_table.s7"/>
        <Effect name="pump.torque_loss_table" switch="pump.torque_loss_table.enabled" magnitude="pump.torque_loss_table.T_0" fit="pump.torque_loss_table.T_0 pump.torque_loss_table.s0 pump.torque_loss_table.s1 pump.torque_loss_table.s2 pump.torque_loss_table.s3 pump.torque_loss_table.s4 pump.torque_loss_table.s5 pump.torque_loss_table.s6 pump.torque_loss_table.s7 pump.torque_loss_table.r0 pump.torque_loss_table.r1 pump.torque_loss_table.r2 pump.torque_loss_table.r3 pump.torque_loss_table.r4 pump.torque_loss_table.r5 pump.torque_loss_table.r6 pump.torque_loss_table.r7"/>
        <Effect name="motor.leak_laminar" switch="motor.leak_laminar.enabled" magnitude="motor.leak_laminar.K" fit="motor.leak_laminar.K"/>
        <Effect name="motor.torque_coulomb" switch="motor.torque_coulomb.enabled" magnitude="motor.torque_coulomb.T_c" fit="motor.torque_coulomb.T_c"/>
        <Effect name="motor.torque_pressure_abs" switch="motor.torque_pressure_abs.enabled" magnitude="motor.torque_pressure_abs.K_m" fit="motor.torque_pressure_abs.K_m"/>
        <Effect name="motor.torque_viscous_mu" switch="motor.torque_viscous_mu.enabled" magnitude="motor.torque_viscous_mu.K_v" fit="motor.torque_viscous_mu.K_v"/>
        <Effect name="motor.torque_hydrodynamic" switch="motor.torque_hydrodynamic.enabled" magnitude="motor.torque_hydrodynamic.K_h" fit="motor.torque_hydrodynamic.K_h"/>
        <Effect name="motor.leak_laminar_mu" switch="motor.leak_laminar_mu.enabled" magnitude="motor.leak_laminar_mu.K_mu" fit="motor.leak_laminar_mu.K_mu"/>
        <Effect name="motor.leak_turbulent" switch="motor.leak_turbulent.enabled" magnitude="motor.leak_turbulent.K_t" fit="motor.leak_turbulent.K_t"/>
        <Effect name="motor.leak_speed" switch="motor.leak_speed.enabled" magnitude="motor.leak_speed.C" fit="motor.leak_speed.C"/>
        <Effect name="motor.leak_regression" switch="motor.leak_regression.enabled" magnitude="motor.leak_regression.alpha0" fit="motor.leak_regression.alpha0 motor.leak_regression.beta1 motor.leak_regression.beta2 motor.leak_regression.beta3"/>
        <Effect name="motor.leak_motoring" switch="motor.leak_motoring.enabled" magnitude="motor.leak_motoring.K_m" fit="motor.leak_motoring.K_m"/>
        <Effect name="motor.torque_viscous" switch="motor.torque_viscous.enabled" magnitude="motor.torque_viscous.B" fit="motor.torque_viscous.B"/>
        <Effect name="motor.torque_stribeck" switch="motor.torque_stribeck.enabled" magnitude="motor.torque_stribeck.T_s" fit="motor.torque_stribeck.T_s motor.torque_stribeck.w_s"/>
        <Effect name="motor.torque_pressure" switch="motor.torque_pressure.enabled" magnitude="motor.torque_pressure.c_p" fit="motor.torque_pressure.c_p"/>
        <Effect name="motor.leak_table" switch="motor.leak_table.enabled" magnitude="motor.leak_table.K" fit="motor.leak_table.K motor.leak_table.s0 motor.leak_table.s1 motor.leak_table.s2 motor.leak_table.s3 motor.leak_table.s4 motor.leak_table.s5 motor.leak_table.s6 motor.leak_table.s7"/>
        <Effect name="motor.torque_loss_table" switch="motor.torque_loss_table.enabled" magnitude="motor.torque_loss_table.T_0" fit="motor.torque_loss_table.T_0 motor.torque_loss_table.s0 motor.torque_loss_table.s1 motor.torque_loss_table.s2 motor.torque_loss_table.s3 motor.torque_loss_table.s4 motor.torque_loss_table.s5 motor.torque_loss_table.s6 motor.torque_loss_table.s7 motor.torque_loss_table.r0 motor.torque_loss_table.r1 motor.torque_loss_table.r2 motor.torque_loss_table.r3 motor.torque_loss_table.r4 motor.torque_loss_table.r5 motor.torque_loss_table.r6 motor.torque_loss_table.r7"/>
        <Effect name="boost.leak_laminar" switch="boost.leak_laminar.enabled" magnitude="boost.leak_laminar.K" fit="boost.leak_laminar.K"/>
        <Effect name="boost.leak_laminar_mu" switch="boost.leak_laminar_mu.enabled" magnitude="boost.leak_laminar_mu.K_mu" fit="boost.leak_laminar_mu.K_mu"/>
        <Effect name="boost.leak_turbulent" switch="boost.leak_turbulent.enabled" magnitude="boost.leak_turbulent.K_t" fit="boost.leak_turbulent.K_t"/>
        <Effect name="boost.leak_speed" switch="boost.leak_speed.enabled" magnitude="boost.leak_speed.C" fit="boost.leak_speed.C"/>
        <Effect name="boost.leak_regression" switch="boost.leak_regression.enabled" magnitude="boost.leak_regression.alpha0" fit="boost.leak_regression.alpha0 boost.leak_regression.beta1 boost.leak_regression.beta2 boost.leak_regression.beta3"/>
        <Effect name="boost.leak_motoring" switch="boost.leak_motoring.enabled" magnitude="boost.leak_motoring.K_m" fit="boost.leak_motoring.K_m"/>
        <Effect name="boost.torque_viscous" switch="boost.torque_viscous.enabled" magnitude="boost.torque_viscous.B" fit="boost.torque_viscous.B"/>
        <Effect name="boost.torque_viscous_mu" switch="boost.torque_viscous_mu.enabled" magnitude="boost.torque_viscous_mu.K_v" fit="boost.torque_viscous_mu.K_v"/>
        <Effect name="boost.torque_coulomb" switch="boost.torque_coulomb.enabled" magnitude="boost.torque_coulomb.T_c" fit="boost.torque_coulomb.T_c"/>
        <Effect name="boost.torque_stribeck" switch="boost.torque_stribeck.enabled" magnitude="boost.torque_stribeck.T_s" fit="boost.torque_stribeck.T_s boost.torque_stribeck.w_s"/>
        <Effect name="boost.torque_pressure" switch="boost.torque_pressure.enabled" magnitude="boost.torque_pressure.c_p" fit="boost.torque_pressure.c_p"/>
        <Effect name="boost.torque_pressure_abs" switch="boost.torque_pressure_abs.enabled" magnitude="boost.torque_pressure_abs.K_m" fit="boost.torque_pressure_abs.K_m"/>
        <Effect name="boost.torque_hydrodynamic" switch="boost.torque_hydrodynamic.enabled" magnitude="boost.torque_hydrodynamic.K_h" fit="boost.torque_hydrodynamic.K_h"/>
        <Effect name="boost.leak_table" switch="boost.leak_table.enabled" magnitude="boost.leak_table.K" fit="boost.leak_table.K boost.leak_table.s0 boost.leak_table.s1 boost.leak_table.s2 boost.leak_table.s3 boost.leak_table.s4 boost.leak_table.s5 boost.leak_table.s6 boost.leak_table.s7"/>
        <Effect name="boost.torque_loss_table" switch="boost.torque_loss_table.enabled" magnitude="boost.torque_loss_table.T_0" fit="boost.torque_loss_table.T_0 boost.torque_loss_table.s0 boost.torque_loss_table.s1 boost.torque_loss_table.s2 boost.torque_loss_table.s3 boost.torque_loss_table.s4 boost.torque_loss_table.s5 boost.torque_loss_table.s6 boost.torque_loss_table.s7 boost.torque_loss_table.r0 boost.torque_loss_table.r1 boost.torque_loss_table.r2 boost.torque_loss_table.r3 boost.torque_loss_table.r4 boost.torque_loss_table.r5 boost.torque_loss_table.r6 boost.torque_loss_table.r7"/>
        <Effect name="boost_relief.leak_laminar" switch="boost_relief.leak_laminar.enabled" magnitude="boost_relief.leak_laminar.K" fit="boost_relief.leak_laminar.K"/>
        <Effect name="makeup_1.leak_laminar" switch="makeup_1.leak_laminar.enabled" magnitude="makeup_1.leak_laminar.K" fit="makeup_1.leak_laminar.K"/>
        <Effect name="makeup_2.leak_laminar" switch="makeup_2.leak_laminar.enabled" magnitude="makeup_2.leak_laminar.K" fit="makeup_2.leak_laminar.K"/>
        <Effect name="relief_check_1.leak_laminar" switch="relief_check_1.leak_laminar.enabled" magnitude="relief_check_1.leak_laminar.K" fit="relief_check_1.leak_laminar.K"/>
        <Effect name="relief_check_2.leak_laminar" switch="relief_check_2.leak_laminar.enabled" magnitude="relief_check_2.leak_laminar.K" fit="relief_check_2.leak_laminar.K"/>
        <Effect name="cross_relief.leak_laminar" switch="cross_relief.leak_laminar.enabled" magnitude="cross_relief.leak_laminar.K" fit="cross_relief.leak_laminar.K"/>
        <Effect name="fluid.entrained_air" switch="fluid.entrained_air.enabled" magnitude="fluid.entrained_air.X0" fit="fluid.entrained_air.X0"/>
        <Effect name="fluid.heating" switch="fluid.heating.enabled" magnitude="fluid.heating.inv_C" fit="fluid.heating.inv_C"/>
        <PlantParameter name="pump.D"/>
        <PlantParameter name="pump_drain.K"/>
        <PlantParameter name="motor.D"/>
        <PlantParameter name="motor_drain.K"/>
        <PlantParameter name="flywheel.J"/>
        <PlantParameter name="flywheel.B"/>
        <PlantParameter name="boost.D"/>
        <PlantParameter name="boost_relief.p_set"/>
        <PlantParameter name="boost_relief.gain"/>
        <PlantParameter name="makeup_1.p_crack"/>
        <PlantParameter name="makeup_1.gain"/>
        <PlantParameter name="makeup_2.p_crack"/>
        <PlantParameter name="makeup_2.gain"/>
        <PlantParameter name="relief_check_1.p_crack"/>
        <PlantParameter name="relief_check_1.gain"/>
        <PlantParameter name="relief_check_2.p_crack"/>
        <PlantParameter name="relief_check_2.gain"/>
        <PlantParameter name="cross_relief.p_set"/>
        <PlantParameter name="cross_relief.gain"/>
        <PlantParameter name="tank.p"/>
        <PlantParameter name="fluid.beta_oil"/>
        <PlantParameter name="fluid.density"/>
        <PlantParameter name="fluid.temperature"/>
        <EnergyCounters switch="energy.enabled" outputs="energy.E_stored energy.eta_cycle energy.E_supplied energy.E_regenerated energy.E_delivered energy.E_assisted energy.E_loss"/>
      </Annotations>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="drive.speed" valueReference="0" description="imposed shaft speed" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.fraction" valueReference="1" description="displacement fraction of D_max, clamped to [-1, 1]" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="flywheel.load_torque" valueReference="2" description="load torque, + opposing positive rotation" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.p" valueReference="3" description="absolute pressure of node P1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="P2.p" valueReference="4" description="absolute pressure of node P2" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="charge.p" valueReference="5" description="absolute pressure of node charge" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="relief_line.p" valueReference="6" description="absolute pressure of node relief_line" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="T.p" valueReference="7" description="absolute pressure of node T" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="P1.beta" valueReference="8" description="effective bulk modulus of the oil at node P1 (with entrained air, if on)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="P2.beta" valueReference="9" description="effective bulk modulus of the oil at node P2 (with entrained air, if on)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="charge.beta" valueReference="10" description="effective bulk modulus of the oil at node charge (with entrained air, if on)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="relief_line.beta" valueReference="11" description="effective bulk modulus of the oil at node relief_line (with entrained air, if on)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="T.beta" valueReference="12" description="effective bulk modulus of the oil at node T (with entrained air, if on)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="drive.torque" valueReference="13" description="torque the drive delivers to hold the speed (drive)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="drive.P_shaft" valueReference="14" description="mechanical power delivered (drive)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="drive.P_loss" valueReference="15" description="power dissipated in drive" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump.q" valueReference="16" description="net flow from a to b (geometric flow minus leakage) (pump)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.q_leak" valueReference="17" description="total leakage from b back to a (pump)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque" valueReference="18" description="torque the unit takes from its shaft (negative when it drives the shaft) (pump)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.speed" valueReference="19" description="shaft speed (pump)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.P_hyd" valueReference="20" description="hydraulic power q (p_b - p_a) delivered (pump)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump.P_shaft" valueReference="21" description="mechanical power torque * speed taken from the shaft (pump)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump.P_leak" valueReference="22" description="power lost to leakage, q_leak (p_b - p_a) (pump)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump.P_friction" valueReference="23" description="power lost to the friction torques, their sum times the speed (pump)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump.dp" valueReference="24" description="pressure rise p_b - p_a across the unit (its load) (pump)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pump.P_loss" valueReference="25" description="power dissipated in pump" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump_drain.q" valueReference="26" description="flow from a to b (pump_drain)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_drain.P_loss" valueReference="27" description="power dissipated in pump_drain" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor.q" valueReference="28" description="net flow from a to b (geometric flow minus leakage) (motor)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.q_leak" valueReference="29" description="total leakage from b back to a (motor)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque" valueReference="30" description="torque the unit takes from its shaft (negative when it drives the shaft) (motor)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.speed" valueReference="31" description="shaft speed (motor)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.P_hyd" valueReference="32" description="hydraulic power q (p_b - p_a) delivered (motor)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor.P_shaft" valueReference="33" description="mechanical power torque * speed taken from the shaft (motor)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor.P_leak" valueReference="34" description="power lost to leakage, q_leak (p_b - p_a) (motor)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor.P_friction" valueReference="35" description="power lost to the friction torques, their sum times the speed (motor)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor.dp" valueReference="36" description="pressure rise p_b - p_a across the unit (its load) (motor)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="motor.P_loss" valueReference="37" description="power dissipated in motor" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor_drain.q" valueReference="38" description="flow from a to b (motor_drain)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor_drain.P_loss" valueReference="39" description="power dissipated in motor_drain" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="flywheel.speed" valueReference="40" description="shaft speed (flywheel)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="flywheel.P_loss" valueReference="41" description="power dissipated in flywheel" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="boost.q" valueReference="42" description="net flow from a to b (geometric flow minus leakage) (boost)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost.q_leak" valueReference="43" description="total leakage from b back to a (boost)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque" valueReference="44" description="torque the unit takes from its shaft (negative when it drives the shaft) (boost)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="boost.speed" valueReference="45" description="shaft speed (boost)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost.P_hyd" valueReference="46" description="hydraulic power q (p_b - p_a) delivered (boost)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="boost.P_shaft" valueReference="47" description="mechanical power torque * speed taken from the shaft (boost)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="boost.P_leak" valueReference="48" description="power lost to leakage, q_leak (p_b - p_a) (boost)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="boost.P_friction" valueReference="49" description="power lost to the friction torques, their sum times the speed (boost)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="boost.dp" valueReference="50" description="pressure rise p_b - p_a across the unit (its load) (boost)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="boost.P_loss" valueReference="51" description="power dissipated in boost" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="boost_relief.q" valueReference="52" description="flow from a to b (boost_relief)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost_relief.P_loss" valueReference="53" description="power dissipated in boost_relief" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_1.q" valueReference="54" description="flow from a to b (makeup_1)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_1.P_loss" valueReference="55" description="power dissipated in makeup_1" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_2.q" valueReference="56" description="flow from a to b (makeup_2)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_2.P_loss" valueReference="57" description="power dissipated in makeup_2" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_1.q" valueReference="58" description="flow from a to b (relief_check_1)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_1.P_loss" valueReference="59" description="power dissipated in relief_check_1" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_2.q" valueReference="60" description="flow from a to b (relief_check_2)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_2.P_loss" valueReference="61" description="power dissipated in relief_check_2" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="cross_relief.q" valueReference="62" description="flow from a to b (cross_relief)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="cross_relief.P_loss" valueReference="63" description="power dissipated in cross_relief" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="tank.P_loss" valueReference="64" description="power dissipated in tank" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.enabled" valueReference="65" description="integrates the energy counters energy.E_* (and so E_stored and eta_cycle); the powers and losses are outputs either way" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="energy.P_supplied" valueReference="66" description="power the drives supply (negative: regenerating)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.P_delivered" valueReference="67" description="power delivered to external loads (negative: the loads drive)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.P_loss" valueReference="68" description="power dissipated in all components" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_stored" valueReference="69" description="energy stored since the start (kinetic, height, gas, oil): supplied - regenerated - delivered + assisted - loss (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.eta_cycle" valueReference="70" description="cycle efficiency: (E_delivered + E_regenerated) / (E_supplied + E_assisted), useful out over in for resistive and assistive phases (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_supplied" valueReference="71" description="energy the drives supplied while motoring (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_regenerated" valueReference="72" description="energy the drives took back while regenerating (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_delivered" valueReference="73" description="energy delivered to external loads (resistive phases) (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_assisted" valueReference="74" description="energy external loads gave to the plant (assistive phases) (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_loss" valueReference="75" description="energy dissipated in the components (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="pump.D" valueReference="76" description="geometric displacement per revolution" causality="parameter" variability="fixed">
      <Real unit="m3/rev" start="1.055e-5" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar.enabled" valueReference="77" description="switches on the effect of pump: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar.K" valueReference="78" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="1.48167e-11" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar.q" valueReference="79" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar.q_visc" valueReference="80" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar_mu.enabled" valueReference="81" description="switches on the effect of pump: laminar leakage K_mu dp / mu, growing as the oil thins with temperature" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar_mu.K_mu" valueReference="82" description="leakage coefficient times the dynamic viscosity" causality="parameter" variability="tunable">
      <Real unit="m3" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar_mu.q" valueReference="83" description="laminar leakage K_mu dp / mu, growing as the oil thins with temperature (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_turbulent.enabled" valueReference="84" description="switches on the effect of pump: turbulent (square-root) leakage K_t dp / sqrt(|dp| + dp_s) across the unit" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_turbulent.K_t" valueReference="85" description="turbulent leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa0.5)" start="0.0" min="0.0" max="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_turbulent.dp_s" valueReference="86" description="pressure below which the square root becomes linear" causality="parameter" variability="tunable">
      <Real unit="Pa" start="10000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_turbulent.q" valueReference="87" description="turbulent (square-root) leakage K_t dp / sqrt(|dp| + dp_s) across the unit (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_speed.enabled" valueReference="88" description="switches on the effect of pump: speed-dependent leakage C |w| dp across the unit" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_speed.C" valueReference="89" description="leakage coefficient per unit of shaft speed" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa.rad/s)" start="0.0" min="0.0" max="1e-9"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_speed.q" valueReference="90" description="speed-dependent leakage C |w| dp across the unit (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_regression.enabled" valueReference="91" description="switches on the effect of pump: the thesis&apos;s regression alpha0 + beta1 |dp| + beta2 sqrt|dp| + beta3 ln T, clipped at 0, from the high port to the low one" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_regression.alpha0" valueReference="92" description="intercept" causality="parameter" variability="tunable">
      <Real unit="m3/s" start="0.0" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_regression.beta1" valueReference="93" description="coefficient of |dp|" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="-1e-6" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_regression.beta2" valueReference="94" description="coefficient of sqrt(|dp|)" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa0.5)" start="0.0" min="-0.001" max="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_regression.beta3" valueReference="95" description="coefficient of ln(T / 1 K)" causality="parameter" variability="tunable">
      <Real unit="m3/s" start="0.0" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_regression.dp_s" valueReference="96" description="pressure over which the leakage changes direction" causality="parameter" variability="tunable">
      <Real unit="Pa" start="10000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_regression.q" valueReference="97" description="the thesis&apos;s regression alpha0 + beta1 |dp| + beta2 sqrt|dp| + beta3 ln T, clipped at 0, from the high port to the low one (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_motoring.enabled" valueReference="98" description="switches on the effect of pump: two-quadrant pumping: where the pressure would drive the unit as a motor (w dp &lt; 0) it bypasses K_m dp, opening over the motoring speed w_c" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_motoring.K_m" valueReference="99" description="bypass coefficient of the unit driven as a motor" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_motoring.w_c" valueReference="100" description="motoring speed over which the bypass opens" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="2.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_motoring.q" valueReference="101" description="two-quadrant pumping: where the pressure would drive the unit as a motor (w dp &lt; 0) it bypasses K_m dp, opening over the motoring speed w_c (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous.enabled" valueReference="102" description="switches on the effect of pump: viscous friction torque B w" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous.B" valueReference="103" description="viscous friction coefficient" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous.T" valueReference="104" description="viscous friction torque B w (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous.T_visc" valueReference="105" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous_mu.enabled" valueReference="106" description="switches on the effect of pump: viscous friction torque K_v mu w, proportional to the oil&apos;s dynamic viscosity" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous_mu.K_v" valueReference="107" description="viscous loss per viscosity (torque / (mu w))" causality="parameter" variability="tunable">
      <Real unit="m3" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous_mu.T" valueReference="108" description="viscous friction torque K_v mu w, proportional to the oil&apos;s dynamic viscosity (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_coulomb.enabled" valueReference="109" description="switches on the effect of pump: Coulomb friction torque T_c tanh(w / w_c)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_coulomb.T_c" valueReference="110" description="Coulomb friction torque" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_coulomb.w_c" valueReference="111" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_coulomb.T" valueReference="112" description="Coulomb friction torque T_c tanh(w / w_c) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_stribeck.enabled" valueReference="113" description="switches on the effect of pump: Stribeck breakaway torque T_s exp(-(w/w_s)^2) tanh(w / w_c) on top of Coulomb" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_stribeck.T_s" valueReference="114" description="breakaway torque above Coulomb" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_stribeck.w_s" valueReference="115" description="Stribeck speed" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="5.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_stribeck.w_c" valueReference="116" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="0.5" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_stribeck.T" valueReference="117" description="Stribeck breakaway torque T_s exp(-(w/w_s)^2) tanh(w / w_c) on top of Coulomb (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure.enabled" valueReference="118" description="switches on the effect of pump: friction torque proportional to the pressure load, c_p D |dp| tanh(w / w_c): a fraction of the unit&apos;s ideal torque" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure.c_p" valueReference="119" description="friction torque as a fraction of the ideal torque D |dp|" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure.w_c" valueReference="120" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure.T" valueReference="121" description="friction torque proportional to the pressure load, c_p D |dp| tanh(w / w_c): a fraction of the unit&apos;s ideal torque (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure_abs.enabled" valueReference="122" description="switches on the effect of pump: friction torque proportional to the pressure difference, K_m |dp| tanh(w / w_c) (K_m = c_p D)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure_abs.K_m" valueReference="123" description="torque per pressure difference" causality="parameter" variability="tunable">
      <Real unit="m3/rad" start="0.0" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure_abs.w_c" valueReference="124" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure_abs.T" valueReference="125" description="friction torque proportional to the pressure difference, K_m |dp| tanh(w / w_c) (K_m = c_p D) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_hydrodynamic.enabled" valueReference="126" description="switches on the effect of pump: hydrodynamic (churning) torque K_h w |w|" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_hydrodynamic.K_h" valueReference="127" description="torque per speed squared" causality="parameter" variability="tunable">
      <Real unit="N.m.s2/rad2" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_hydrodynamic.T" valueReference="128" description="hydrodynamic (churning) torque K_h w |w| (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.enabled" valueReference="129" description="switches on the effect of pump: leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.K" valueReference="130" description="leakage coefficient the slopes are relative to" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s0" valueReference="131" description="slope relative to the magnitude, from this knot on at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s1" valueReference="132" description="slope relative to the magnitude, from this knot on at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s2" valueReference="133" description="slope relative to the magnitude, from this knot on at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s3" valueReference="134" description="slope relative to the magnitude, from this knot on at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s4" valueReference="135" description="slope relative to the magnitude, from this knot on at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s5" valueReference="136" description="slope relative to the magnitude, from this knot on at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s6" valueReference="137" description="slope relative to the magnitude, from this knot on at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s7" valueReference="138" description="slope relative to the magnitude, from this knot on at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.dp_span" valueReference="139" description="pressure difference of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="Pa" start="20000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.q" valueReference="140" description="leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2 (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.enabled" valueReference="141" description="switches on the effect of pump: friction torque over the shaft&apos;s speed and the unit&apos;s pressure load, T_0 tanh(w / w_c) [L(|w|) + |dp| / dp_span M(|w|)], L through s0..s7 and M through r0..r7 at the knots w_span (k/7)^2 (no load away from a pump or motor)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.T_0" valueReference="142" description="torque scale of the curve" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s0" valueReference="143" description="level relative to the magnitude at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s1" valueReference="144" description="level relative to the magnitude at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s2" valueReference="145" description="level relative to the magnitude at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s3" valueReference="146" description="level relative to the magnitude at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s4" valueReference="147" description="level relative to the magnitude at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s5" valueReference="148" description="level relative to the magnitude at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s6" valueReference="149" description="level relative to the magnitude at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s7" valueReference="150" description="level relative to the magnitude at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.r0" valueReference="151" description="excess at the load dp_span relative to the magnitude, at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.r1" valueReference="152" description="excess at the load dp_span relative to the magnitude, at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.r2" valueReference="153" description="excess at the load dp_span relative to the magnitude, at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.r3" valueReference="154" description="excess at the load dp_span relative to the magnitude, at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.r4" valueReference="155" description="excess at the load dp_span relative to the magnitude, at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.r5" valueReference="156" description="excess at the load dp_span relative to the magnitude, at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.r6" valueReference="157" description="excess at the load dp_span relative to the magnitude, at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.r7" valueReference="158" description="excess at the load dp_span relative to the magnitude, at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.w_span" valueReference="159" description="speed of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="300.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.dp_span" valueReference="160" description="pressure load at which the load curve M holds: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="Pa" start="20000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.w_c" valueReference="161" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.T" valueReference="162" description="friction torque over the shaft&apos;s speed and the unit&apos;s pressure load, T_0 tanh(w / w_c) [L(|w|) + |dp| / dp_span M(|w|)], L through s0..s7 and M through r0..r7 at the knots w_span (k/7)^2 (no load away from a pump or motor) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_drain.K" valueReference="163" description="leakage coefficient" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="1e-13" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="motor.D" valueReference="164" description="geometric displacement per revolution" causality="parameter" variability="fixed">
      <Real unit="m3/rev" start="1.055e-5" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_laminar.enabled" valueReference="165" description="switches on the effect of motor: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_laminar.K" valueReference="166" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="9.25e-12" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_laminar.q" valueReference="167" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_laminar.q_visc" valueReference="168" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_coulomb.enabled" valueReference="169" description="switches on the effect of motor: Coulomb friction torque T_c tanh(w / w_c)" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_coulomb.T_c" valueReference="170" description="Coulomb friction torque" causality="parameter" variability="tunable">
      <Real unit="N.m" start="1.691" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_coulomb.w_c" valueReference="171" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_coulomb.T" valueReference="172" description="Coulomb friction torque T_c tanh(w / w_c) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_pressure_abs.enabled" valueReference="173" description="switches on the effect of motor: friction torque proportional to the pressure difference, K_m |dp| tanh(w / w_c) (K_m = c_p D)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_pressure_abs.K_m" valueReference="174" description="torque per pressure difference" causality="parameter" variability="tunable">
      <Real unit="m3/rad" start="1e-8" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_pressure_abs.w_c" valueReference="175" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_pressure_abs.T" valueReference="176" description="friction torque proportional to the pressure difference, K_m |dp| tanh(w / w_c) (K_m = c_p D) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_viscous_mu.enabled" valueReference="177" description="switches on the effect of motor: viscous friction torque K_v mu w, proportional to the oil&apos;s dynamic viscosity" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_viscous_mu.K_v" valueReference="178" description="viscous loss per viscosity (torque / (mu w))" causality="parameter" variability="tunable">
      <Real unit="m3" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_viscous_mu.T" valueReference="179" description="viscous friction torque K_v mu w, proportional to the oil&apos;s dynamic viscosity (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_hydrodynamic.enabled" valueReference="180" description="switches on the effect of motor: hydrodynamic (churning) torque K_h w |w|" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_hydrodynamic.K_h" valueReference="181" description="torque per speed squared" causality="parameter" variability="tunable">
      <Real unit="N.m.s2/rad2" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_hydrodynamic.T" valueReference="182" description="hydrodynamic (churning) torque K_h w |w| (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_laminar_mu.enabled" valueReference="183" description="switches on the effect of motor: laminar leakage K_mu dp / mu, growing as the oil thins with temperature" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_laminar_mu.K_mu" valueReference="184" description="leakage coefficient times the dynamic viscosity" causality="parameter" variability="tunable">
      <Real unit="m3" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_laminar_mu.q" valueReference="185" description="laminar leakage K_mu dp / mu, growing as the oil thins with temperature (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_turbulent.enabled" valueReference="186" description="switches on the effect of motor: turbulent (square-root) leakage K_t dp / sqrt(|dp| + dp_s) across the unit" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_turbulent.K_t" valueReference="187" description="turbulent leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa0.5)" start="0.0" min="0.0" max="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_turbulent.dp_s" valueReference="188" description="pressure below which the square root becomes linear" causality="parameter" variability="tunable">
      <Real unit="Pa" start="10000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_turbulent.q" valueReference="189" description="turbulent (square-root) leakage K_t dp / sqrt(|dp| + dp_s) across the unit (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_speed.enabled" valueReference="190" description="switches on the effect of motor: speed-dependent leakage C |w| dp across the unit" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_speed.C" valueReference="191" description="leakage coefficient per unit of shaft speed" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa.rad/s)" start="0.0" min="0.0" max="1e-9"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_speed.q" valueReference="192" description="speed-dependent leakage C |w| dp across the unit (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_regression.enabled" valueReference="193" description="switches on the effect of motor: the thesis&apos;s regression alpha0 + beta1 |dp| + beta2 sqrt|dp| + beta3 ln T, clipped at 0, from the high port to the low one" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_regression.alpha0" valueReference="194" description="intercept" causality="parameter" variability="tunable">
      <Real unit="m3/s" start="0.0" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_regression.beta1" valueReference="195" description="coefficient of |dp|" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="-1e-6" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_regression.beta2" valueReference="196" description="coefficient of sqrt(|dp|)" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa0.5)" start="0.0" min="-0.001" max="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_regression.beta3" valueReference="197" description="coefficient of ln(T / 1 K)" causality="parameter" variability="tunable">
      <Real unit="m3/s" start="0.0" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_regression.dp_s" valueReference="198" description="pressure over which the leakage changes direction" causality="parameter" variability="tunable">
      <Real unit="Pa" start="10000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_regression.q" valueReference="199" description="the thesis&apos;s regression alpha0 + beta1 |dp| + beta2 sqrt|dp| + beta3 ln T, clipped at 0, from the high port to the low one (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_motoring.enabled" valueReference="200" description="switches on the effect of motor: two-quadrant pumping: where the pressure would drive the unit as a motor (w dp &lt; 0) it bypasses K_m dp, opening over the motoring speed w_c" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_motoring.K_m" valueReference="201" description="bypass coefficient of the unit driven as a motor" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_motoring.w_c" valueReference="202" description="motoring speed over which the bypass opens" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="2.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_motoring.q" valueReference="203" description="two-quadrant pumping: where the pressure would drive the unit as a motor (w dp &lt; 0) it bypasses K_m dp, opening over the motoring speed w_c (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_viscous.enabled" valueReference="204" description="switches on the effect of motor: viscous friction torque B w" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_viscous.B" valueReference="205" description="viscous friction coefficient" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_viscous.T" valueReference="206" description="viscous friction torque B w (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_viscous.T_visc" valueReference="207" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_stribeck.enabled" valueReference="208" description="switches on the effect of motor: Stribeck breakaway torque T_s exp(-(w/w_s)^2) tanh(w / w_c) on top of Coulomb" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_stribeck.T_s" valueReference="209" description="breakaway torque above Coulomb" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_stribeck.w_s" valueReference="210" description="Stribeck speed" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="5.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_stribeck.w_c" valueReference="211" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="0.5" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_stribeck.T" valueReference="212" description="Stribeck breakaway torque T_s exp(-(w/w_s)^2) tanh(w / w_c) on top of Coulomb (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_pressure.enabled" valueReference="213" description="switches on the effect of motor: friction torque proportional to the pressure load, c_p D |dp| tanh(w / w_c): a fraction of the unit&apos;s ideal torque" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_pressure.c_p" valueReference="214" description="friction torque as a fraction of the ideal torque D |dp|" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_pressure.w_c" valueReference="215" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_pressure.T" valueReference="216" description="friction torque proportional to the pressure load, c_p D |dp| tanh(w / w_c): a fraction of the unit&apos;s ideal torque (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_table.enabled" valueReference="217" description="switches on the effect of motor: leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_table.K" valueReference="218" description="leakage coefficient the slopes are relative to" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_table.s0" valueReference="219" description="slope relative to the magnitude, from this knot on at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_table.s1" valueReference="220" description="slope relative to the magnitude, from this knot on at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_table.s2" valueReference="221" description="slope relative to the magnitude, from this knot on at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_table.s3" valueReference="222" description="slope relative to the magnitude, from this knot on at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_table.s4" valueReference="223" description="slope relative to the magnitude, from this knot on at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_table.s5" valueReference="224" description="slope relative to the magnitude, from this knot on at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_table.s6" valueReference="225" description="slope relative to the magnitude, from this knot on at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_table.s7" valueReference="226" description="slope relative to the magnitude, from this knot on at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_table.dp_span" valueReference="227" description="pressure difference of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="Pa" start="20000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_table.q" valueReference="228" description="leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2 (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.enabled" valueReference="229" description="switches on the effect of motor: friction torque over the shaft&apos;s speed and the unit&apos;s pressure load, T_0 tanh(w / w_c) [L(|w|) + |dp| / dp_span M(|w|)], L through s0..s7 and M through r0..r7 at the knots w_span (k/7)^2 (no load away from a pump or motor)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.T_0" valueReference="230" description="torque scale of the curve" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.s0" valueReference="231" description="level relative to the magnitude at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.s1" valueReference="232" description="level relative to the magnitude at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.s2" valueReference="233" description="level relative to the magnitude at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.s3" valueReference="234" description="level relative to the magnitude at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.s4" valueReference="235" description="level relative to the magnitude at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.s5" valueReference="236" description="level relative to the magnitude at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.s6" valueReference="237" description="level relative to the magnitude at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.s7" valueReference="238" description="level relative to the magnitude at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.r0" valueReference="239" description="excess at the load dp_span relative to the magnitude, at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.r1" valueReference="240" description="excess at the load dp_span relative to the magnitude, at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.r2" valueReference="241" description="excess at the load dp_span relative to the magnitude, at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.r3" valueReference="242" description="excess at the load dp_span relative to the magnitude, at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.r4" valueReference="243" description="excess at the load dp_span relative to the magnitude, at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.r5" valueReference="244" description="excess at the load dp_span relative to the magnitude, at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.r6" valueReference="245" description="excess at the load dp_span relative to the magnitude, at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.r7" valueReference="246" description="excess at the load dp_span relative to the magnitude, at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.w_span" valueReference="247" description="speed of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="300.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.dp_span" valueReference="248" description="pressure load at which the load curve M holds: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="Pa" start="20000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.w_c" valueReference="249" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.T" valueReference="250" description="friction torque over the shaft&apos;s speed and the unit&apos;s pressure load, T_0 tanh(w / w_c) [L(|w|) + |dp| / dp_span M(|w|)], L through s0..s7 and M through r0..r7 at the knots w_span (k/7)^2 (no load away from a pump or motor) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor_drain.K" valueReference="251" description="leakage coefficient" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="1e-13" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="flywheel.J" valueReference="252" description="moment of inertia" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.1635" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="flywheel.B" valueReference="253" description="viscous loss" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.D" valueReference="254" description="geometric displacement per revolution" causality="parameter" variability="fixed">
      <Real unit="m3/rev" start="1.76e-6" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_laminar.enabled" valueReference="255" description="switches on the effect of boost: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_laminar.K" valueReference="256" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_laminar.q" valueReference="257" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_laminar.q_visc" valueReference="258" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_laminar_mu.enabled" valueReference="259" description="switches on the effect of boost: laminar leakage K_mu dp / mu, growing as the oil thins with temperature" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_laminar_mu.K_mu" valueReference="260" description="leakage coefficient times the dynamic viscosity" causality="parameter" variability="tunable">
      <Real unit="m3" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_laminar_mu.q" valueReference="261" description="laminar leakage K_mu dp / mu, growing as the oil thins with temperature (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_turbulent.enabled" valueReference="262" description="switches on the effect of boost: turbulent (square-root) leakage K_t dp / sqrt(|dp| + dp_s) across the unit" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_turbulent.K_t" valueReference="263" description="turbulent leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa0.5)" start="0.0" min="0.0" max="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_turbulent.dp_s" valueReference="264" description="pressure below which the square root becomes linear" causality="parameter" variability="tunable">
      <Real unit="Pa" start="10000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_turbulent.q" valueReference="265" description="turbulent (square-root) leakage K_t dp / sqrt(|dp| + dp_s) across the unit (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_speed.enabled" valueReference="266" description="switches on the effect of boost: speed-dependent leakage C |w| dp across the unit" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_speed.C" valueReference="267" description="leakage coefficient per unit of shaft speed" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa.rad/s)" start="0.0" min="0.0" max="1e-9"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_speed.q" valueReference="268" description="speed-dependent leakage C |w| dp across the unit (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_regression.enabled" valueReference="269" description="switches on the effect of boost: the thesis&apos;s regression alpha0 + beta1 |dp| + beta2 sqrt|dp| + beta3 ln T, clipped at 0, from the high port to the low one" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_regression.alpha0" valueReference="270" description="intercept" causality="parameter" variability="tunable">
      <Real unit="m3/s" start="0.0" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_regression.beta1" valueReference="271" description="coefficient of |dp|" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="-1e-6" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_regression.beta2" valueReference="272" description="coefficient of sqrt(|dp|)" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa0.5)" start="0.0" min="-0.001" max="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_regression.beta3" valueReference="273" description="coefficient of ln(T / 1 K)" causality="parameter" variability="tunable">
      <Real unit="m3/s" start="0.0" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_regression.dp_s" valueReference="274" description="pressure over which the leakage changes direction" causality="parameter" variability="tunable">
      <Real unit="Pa" start="10000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_regression.q" valueReference="275" description="the thesis&apos;s regression alpha0 + beta1 |dp| + beta2 sqrt|dp| + beta3 ln T, clipped at 0, from the high port to the low one (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_motoring.enabled" valueReference="276" description="switches on the effect of boost: two-quadrant pumping: where the pressure would drive the unit as a motor (w dp &lt; 0) it bypasses K_m dp, opening over the motoring speed w_c" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_motoring.K_m" valueReference="277" description="bypass coefficient of the unit driven as a motor" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_motoring.w_c" valueReference="278" description="motoring speed over which the bypass opens" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="2.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_motoring.q" valueReference="279" description="two-quadrant pumping: where the pressure would drive the unit as a motor (w dp &lt; 0) it bypasses K_m dp, opening over the motoring speed w_c (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_viscous.enabled" valueReference="280" description="switches on the effect of boost: viscous friction torque B w" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_viscous.B" valueReference="281" description="viscous friction coefficient" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_viscous.T" valueReference="282" description="viscous friction torque B w (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_viscous.T_visc" valueReference="283" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_viscous_mu.enabled" valueReference="284" description="switches on the effect of boost: viscous friction torque K_v mu w, proportional to the oil&apos;s dynamic viscosity" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_viscous_mu.K_v" valueReference="285" description="viscous loss per viscosity (torque / (mu w))" causality="parameter" variability="tunable">
      <Real unit="m3" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_viscous_mu.T" valueReference="286" description="viscous friction torque K_v mu w, proportional to the oil&apos;s dynamic viscosity (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_coulomb.enabled" valueReference="287" description="switches on the effect of boost: Coulomb friction torque T_c tanh(w / w_c)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_coulomb.T_c" valueReference="288" description="Coulomb friction torque" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_coulomb.w_c" valueReference="289" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_coulomb.T" valueReference="290" description="Coulomb friction torque T_c tanh(w / w_c) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_stribeck.enabled" valueReference="291" description="switches on the effect of boost: Stribeck breakaway torque T_s exp(-(w/w_s)^2) tanh(w / w_c) on top of Coulomb" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_stribeck.T_s" valueReference="292" description="breakaway torque above Coulomb" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_stribeck.w_s" valueReference="293" description="Stribeck speed" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="5.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_stribeck.w_c" valueReference="294" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="0.5" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_stribeck.T" valueReference="295" description="Stribeck breakaway torque T_s exp(-(w/w_s)^2) tanh(w / w_c) on top of Coulomb (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_pressure.enabled" valueReference="296" description="switches on the effect of boost: friction torque proportional to the pressure load, c_p D |dp| tanh(w / w_c): a fraction of the unit&apos;s ideal torque" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_pressure.c_p" valueReference="297" description="friction torque as a fraction of the ideal torque D |dp|" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_pressure.w_c" valueReference="298" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_pressure.T" valueReference="299" description="friction torque proportional to the pressure load, c_p D |dp| tanh(w / w_c): a fraction of the unit&apos;s ideal torque (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_pressure_abs.enabled" valueReference="300" description="switches on the effect of boost: friction torque proportional to the pressure difference, K_m |dp| tanh(w / w_c) (K_m = c_p D)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_pressure_abs.K_m" valueReference="301" description="torque per pressure difference" causality="parameter" variability="tunable">
      <Real unit="m3/rad" start="0.0" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_pressure_abs.w_c" valueReference="302" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_pressure_abs.T" valueReference="303" description="friction torque proportional to the pressure difference, K_m |dp| tanh(w / w_c) (K_m = c_p D) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_hydrodynamic.enabled" valueReference="304" description="switches on the effect of boost: hydrodynamic (churning) torque K_h w |w|" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_hydrodynamic.K_h" valueReference="305" description="torque per speed squared" causality="parameter" variability="tunable">
      <Real unit="N.m.s2/rad2" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_hydrodynamic.T" valueReference="306" description="hydrodynamic (churning) torque K_h w |w| (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_table.enabled" valueReference="307" description="switches on the effect of boost: leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_table.K" valueReference="308" description="leakage coefficient the slopes are relative to" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_table.s0" valueReference="309" description="slope relative to the magnitude, from this knot on at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_table.s1" valueReference="310" description="slope relative to the magnitude, from this knot on at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_table.s2" valueReference="311" description="slope relative to the magnitude, from this knot on at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_table.s3" valueReference="312" description="slope relative to the magnitude, from this knot on at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_table.s4" valueReference="313" description="slope relative to the magnitude, from this knot on at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_table.s5" valueReference="314" description="slope relative to the magnitude, from this knot on at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_table.s6" valueReference="315" description="slope relative to the magnitude, from this knot on at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_table.s7" valueReference="316" description="slope relative to the magnitude, from this knot on at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_table.dp_span" valueReference="317" description="pressure difference of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="Pa" start="20000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_table.q" valueReference="318" description="leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2 (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.enabled" valueReference="319" description="switches on the effect of boost: friction torque over the shaft&apos;s speed and the unit&apos;s pressure load, T_0 tanh(w / w_c) [L(|w|) + |dp| / dp_span M(|w|)], L through s0..s7 and M through r0..r7 at the knots w_span (k/7)^2 (no load away from a pump or motor)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.T_0" valueReference="320" description="torque scale of the curve" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.s0" valueReference="321" description="level relative to the magnitude at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.s1" valueReference="322" description="level relative to the magnitude at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.s2" valueReference="323" description="level relative to the magnitude at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.s3" valueReference="324" description="level relative to the magnitude at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.s4" valueReference="325" description="level relative to the magnitude at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.s5" valueReference="326" description="level relative to the magnitude at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.s6" valueReference="327" description="level relative to the magnitude at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.s7" valueReference="328" description="level relative to the magnitude at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.r0" valueReference="329" description="excess at the load dp_span relative to the magnitude, at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.r1" valueReference="330" description="excess at the load dp_span relative to the magnitude, at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.r2" valueReference="331" description="excess at the load dp_span relative to the magnitude, at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.r3" valueReference="332" description="excess at the load dp_span relative to the magnitude, at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.r4" valueReference="333" description="excess at the load dp_span relative to the magnitude, at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.r5" valueReference="334" description="excess at the load dp_span relative to the magnitude, at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.r6" valueReference="335" description="excess at the load dp_span relative to the magnitude, at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.r7" valueReference="336" description="excess at the load dp_span relative to the magnitude, at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.w_span" valueReference="337" description="speed of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="300.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.dp_span" valueReference="338" description="pressure load at which the load curve M holds: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="Pa" start="20000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.w_c" valueReference="339" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.T" valueReference="340" description="friction torque over the shaft&apos;s speed and the unit&apos;s pressure load, T_0 tanh(w / w_c) [L(|w|) + |dp| / dp_span M(|w|)], L through s0..s7 and M through r0..r7 at the knots w_span (k/7)^2 (no load away from a pump or motor) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="boost_relief.p_set" valueReference="341" description="setting (pressure difference)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="1000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost_relief.gain" valueReference="342" description="flow gain above the setting" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="boost_relief.leak_laminar.enabled" valueReference="343" description="switches on the effect of boost_relief: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost_relief.leak_laminar.K" valueReference="344" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="boost_relief.leak_laminar.q" valueReference="345" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost_relief.leak_laminar.q_visc" valueReference="346" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_1.p_crack" valueReference="347" description="cracking pressure difference" causality="parameter" variability="fixed">
      <Real unit="Pa" start="34500.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_1.gain" valueReference="348" description="flow gain above cracking" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_1.leak_laminar.enabled" valueReference="349" description="switches on the effect of makeup_1: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_1.leak_laminar.K" valueReference="350" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_1.leak_laminar.q" valueReference="351" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_1.leak_laminar.q_visc" valueReference="352" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_2.p_crack" valueReference="353" description="cracking pressure difference" causality="parameter" variability="fixed">
      <Real unit="Pa" start="34500.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_2.gain" valueReference="354" description="flow gain above cracking" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_2.leak_laminar.enabled" valueReference="355" description="switches on the effect of makeup_2: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_2.leak_laminar.K" valueReference="356" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_2.leak_laminar.q" valueReference="357" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_2.leak_laminar.q_visc" valueReference="358" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_1.p_crack" valueReference="359" description="cracking pressure difference" causality="parameter" variability="fixed">
      <Real unit="Pa" start="34500.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_1.gain" valueReference="360" description="flow gain above cracking" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_1.leak_laminar.enabled" valueReference="361" description="switches on the effect of relief_check_1: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_1.leak_laminar.K" valueReference="362" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_1.leak_laminar.q" valueReference="363" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_1.leak_laminar.q_visc" valueReference="364" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_2.p_crack" valueReference="365" description="cracking pressure difference" causality="parameter" variability="fixed">
      <Real unit="Pa" start="34500.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_2.gain" valueReference="366" description="flow gain above cracking" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_2.leak_laminar.enabled" valueReference="367" description="switches on the effect of relief_check_2: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_2.leak_laminar.K" valueReference="368" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_2.leak_laminar.q" valueReference="369" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_2.leak_laminar.q_visc" valueReference="370" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="cross_relief.p_set" valueReference="371" description="setting (pressure difference)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="7500000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cross_relief.gain" valueReference="372" description="flow gain above the setting" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="cross_relief.leak_laminar.enabled" valueReference="373" description="switches on the effect of cross_relief: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="cross_relief.leak_laminar.K" valueReference="374" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="cross_relief.leak_laminar.q" valueReference="375" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="cross_relief.leak_laminar.q_visc" valueReference="376" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="tank.p" valueReference="377" description="absolute pressure of the reservoir" causality="parameter" variability="fixed">
      <Real unit="Pa" start="100000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.p0" valueReference="378" description="initial absolute pressure of node P1" causality="parameter" variability="fixed">
      <Real unit="Pa" start="1100000.0" min="1000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.p0" valueReference="379" description="initial absolute pressure of node P2" causality="parameter" variability="fixed">
      <Real unit="Pa" start="1100000.0" min="1000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="charge.p0" valueReference="380" description="initial absolute pressure of node charge" causality="parameter" variability="fixed">
      <Real unit="Pa" start="1100000.0" min="1000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="relief_line.p0" valueReference="381" description="initial absolute pressure of node relief_line" causality="parameter" variability="fixed">
      <Real unit="Pa" start="1100000.0" min="1000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.beta_oil" valueReference="382" description="bulk modulus of the oil without air" causality="parameter" variability="tunable">
      <Real unit="Pa" start="1500000000.0" min="10000000.0" max="10000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.density" valueReference="383" description="oil density at the reference temperature" causality="parameter" variability="tunable">
      <Real unit="kg/m3" start="875.2" min="500.0" max="2000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.expansion" valueReference="384" description="volumetric thermal expansion of the oil" causality="parameter" variability="tunable">
      <Real unit="1/K" start="0.0007" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.temperature" valueReference="385" description="reference temperature: the oil&apos;s, unless it heats, and the one at which the viscosity-dependent coefficients hold" causality="parameter" variability="tunable">
      <Real unit="K" start="313.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.nu_1" valueReference="386" description="kinematic viscosity at T_1 (ASTM D341 through two points)" causality="parameter" variability="tunable">
      <Real unit="m2/s" start="3.2e-5" min="1e-6" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.T_1" valueReference="387" description="temperature of nu_1" causality="parameter" variability="tunable">
      <Real unit="K" start="313.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.nu_2" valueReference="388" description="kinematic viscosity at T_2" causality="parameter" variability="tunable">
      <Real unit="m2/s" start="6.3e-6" min="1e-6" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.T_2" valueReference="389" description="temperature of nu_2" causality="parameter" variability="tunable">
      <Real unit="K" start="373.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.entrained_air.enabled" valueReference="390" description="switches on the effect of the oil: entrained air in the oil (Nykanen bulk modulus, floored at 1e-3 beta_oil)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.entrained_air.X0" valueReference="391" description="volume fraction of free air at p_ref" causality="parameter" variability="tunable">
      <Real unit="1" start="0.02" min="0.0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.entrained_air.n_air" valueReference="392" description="polytropic exponent of the air" causality="parameter" variability="tunable">
      <Real unit="1" start="1.4" min="1.0" max="1.67"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.entrained_air.p_ref" valueReference="393" description="absolute pressure at which X0 is given" causality="parameter" variability="tunable">
      <Real unit="Pa" start="100000.0" min="10000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.enabled" valueReference="394" description="switches on the effect of the oil: oil heated by the plant&apos;s losses: C dT/dt = P_loss - (T - T_sur)/R_th; it thins (ASTM D341)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.inv_C" valueReference="395" description="inverse heat capacity 1/C of the oil and the parts it heats (0: the oil keeps T0)" causality="parameter" variability="tunable">
      <Real unit="K/J" start="0.005" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.R_th" valueReference="396" description="thermal resistance from the oil to the surroundings" causality="parameter" variability="tunable">
      <Real unit="K/W" start="1.0" min="0.0001" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.T_sur" valueReference="397" description="temperature of the surroundings" causality="parameter" variability="tunable">
      <Real unit="K" start="313.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.T0" valueReference="398" description="initial oil temperature" causality="parameter" variability="tunable">
      <Real unit="K" start="313.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.T" valueReference="399" description="oil temperature (its initial value while the heating effect is off)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.P_shed" valueReference="400" description="heat the oil sheds to the surroundings (0 while the heating effect is off)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="solver.rtol" valueReference="401" description="relative tolerance of the embedded integrator, used unless fmi2SetupExperiment defines one" causality="parameter" variability="fixed">
      <Real unit="1" start="1e-6" min="1e-12" max="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="motor_shaft.w" valueReference="402" description="speed of motor_shaft (a state)" causality="local" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(P1.p)" valueReference="403" description="rate of change of P1.p" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="4"/>
    </ScalarVariable>
    <ScalarVariable name="der(P2.p)" valueReference="404" description="rate of change of P2.p" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="5"/>
    </ScalarVariable>
    <ScalarVariable name="der(charge.p)" valueReference="405" description="rate of change of charge.p" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="6"/>
    </ScalarVariable>
    <ScalarVariable name="der(relief_line.p)" valueReference="406" description="rate of change of relief_line.p" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="7"/>
    </ScalarVariable>
    <ScalarVariable name="der(motor_shaft.w)" valueReference="407" description="rate of change of motor_shaft.w" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="403"/>
    </ScalarVariable>
    <ScalarVariable name="der(fluid.heating.T)" valueReference="408" description="rate of change of fluid.heating.T" causality="local" variability="continuous">
      <Real unit="K/s" derivative="400"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_supplied)" valueReference="409" description="rate of change of energy.E_supplied" causality="local" variability="continuous">
      <Real unit="W" derivative="72"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_regenerated)" valueReference="410" description="rate of change of energy.E_regenerated" causality="local" variability="continuous">
      <Real unit="W" derivative="73"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_delivered)" valueReference="411" description="rate of change of energy.E_delivered" causality="local" variability="continuous">
      <Real unit="W" derivative="74"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_assisted)" valueReference="412" description="rate of change of energy.E_assisted" causality="local" variability="continuous">
      <Real unit="W" derivative="75"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_loss)" valueReference="413" description="rate of change of energy.E_loss" causality="local" variability="continuous">
      <Real unit="W" derivative="76"/>
    </ScalarVariable>
    <ScalarVariable name="P1.p_start" valueReference="414" description="initial absolute pressure of node P1 when a run restarts from a measured state; 0: none (p0 and the plant at rest decide)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.p_start" valueReference="415" description="initial absolute pressure of node P2 when a run restarts from a measured state; 0: none (p0 and the plant at rest decide)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="charge.p_start" valueReference="416" description="initial absolute pressure of node charge when a run restarts from a measured state; 0: none (p0 and the plant at rest decide)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="relief_line.p_start" valueReference="417" description="initial absolute pressure of node relief_line when a run restarts from a measured state; 0: none (p0 and the plant at rest decide)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor_shaft.w_start" valueReference="418" description="initial speed of motor_shaft when a run restarts from a measured state (0: at rest)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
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
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="84"/>
      <Unknown index="88"/>
      <Unknown index="91"/>
      <Unknown index="98"/>
      <Unknown index="102"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="109"/>
      <Unknown index="113"/>
      <Unknown index="118"/>
      <Unknown index="122"/>
      <Unknown index="126"/>
      <Unknown index="129"/>
      <Unknown index="141"/>
      <Unknown index="163"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="173"/>
      <Unknown index="177"/>
      <Unknown index="180"/>
      <Unknown index="183"/>
      <Unknown index="186"/>
      <Unknown index="190"/>
      <Unknown index="193"/>
      <Unknown index="200"/>
      <Unknown index="204"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="213"/>
      <Unknown index="217"/>
      <Unknown index="229"/>
      <Unknown index="251"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="262"/>
      <Unknown index="266"/>
      <Unknown index="269"/>
      <Unknown index="276"/>
      <Unknown index="280"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="287"/>
      <Unknown index="291"/>
      <Unknown index="296"/>
      <Unknown index="300"/>
      <Unknown index="304"/>
      <Unknown index="307"/>
      <Unknown index="319"/>
      <Unknown index="341"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
    </Outputs>
    <Derivatives>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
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
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="84"/>
      <Unknown index="88"/>
      <Unknown index="91"/>
      <Unknown index="98"/>
      <Unknown index="102"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="109"/>
      <Unknown index="113"/>
      <Unknown index="118"/>
      <Unknown index="122"/>
      <Unknown index="126"/>
      <Unknown index="129"/>
      <Unknown index="141"/>
      <Unknown index="163"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="173"/>
      <Unknown index="177"/>
      <Unknown index="180"/>
      <Unknown index="183"/>
      <Unknown index="186"/>
      <Unknown index="190"/>
      <Unknown index="193"/>
      <Unknown index="200"/>
      <Unknown index="204"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="213"/>
      <Unknown index="217"/>
      <Unknown index="229"/>
      <Unknown index="251"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="262"/>
      <Unknown index="266"/>
      <Unknown index="269"/>
      <Unknown index="276"/>
      <Unknown index="280"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="287"/>
      <Unknown index="291"/>
      <Unknown index="296"/>
      <Unknown index="300"/>
      <Unknown index="304"/>
      <Unknown index="307"/>
      <Unknown index="319"/>
      <Unknown index="341"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
