<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="hst" guid="{e3cbca17-f52c-d527-a432-1c91ae06dd98}" description="Hydrostatic transmission: variable pump 10.55 cm3/rev, motor 10.55 cm3/rev with a flywheel, boost pump with relief, four check valves, cross-port relief" generationTool="eha 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="6">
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
        <Effect name="pump.torque_loss_table" switch="pump.torque_loss_table.enabled" magnitude="pump.torque_loss_table.T_0" fit="pump.torque_loss_table.T_0 pump.torque_loss_table.s0 pump.torque_loss_table.s1 pump.torque_loss_table.s2 pump.torque_loss_table.s3 pump.torque_loss_table.s4 pump.torque_loss_table.s5 pump.torque_loss_table.s6 pump.torque_loss_table.s7"/>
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
        <Effect name="motor.torque_loss_table" switch="motor.torque_loss_table.enabled" magnitude="motor.torque_loss_table.T_0" fit="motor.torque_loss_table.T_0 motor.torque_loss_table.s0 motor.torque_loss_table.s1 motor.torque_loss_table.s2 motor.torque_loss_table.s3 motor.torque_loss_table.s4 motor.torque_loss_table.s5 motor.torque_loss_table.s6 motor.torque_loss_table.s7"/>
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
        <Effect name="boost.torque_loss_table" switch="boost.torque_loss_table.enabled" magnitude="boost.torque_loss_table.T_0" fit="boost.torque_loss_table.T_0 boost.torque_loss_table.s0 boost.torque_loss_table.s1 boost.torque_loss_table.s2 boost.torque_loss_table.s3 boost.torque_loss_table.s4 boost.torque_loss_table.s5 boost.torque_loss_table.s6 boost.torque_loss_table.s7"/>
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
    <ScalarVariable name="pump.P_loss" valueReference="24" description="power dissipated in pump" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump_drain.q" valueReference="25" description="flow from a to b (pump_drain)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_drain.P_loss" valueReference="26" description="power dissipated in pump_drain" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor.q" valueReference="27" description="net flow from a to b (geometric flow minus leakage) (motor)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.q_leak" valueReference="28" description="total leakage from b back to a (motor)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque" valueReference="29" description="torque the unit takes from its shaft (negative when it drives the shaft) (motor)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.speed" valueReference="30" description="shaft speed (motor)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.P_hyd" valueReference="31" description="hydraulic power q (p_b - p_a) delivered (motor)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor.P_shaft" valueReference="32" description="mechanical power torque * speed taken from the shaft (motor)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor.P_leak" valueReference="33" description="power lost to leakage, q_leak (p_b - p_a) (motor)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor.P_friction" valueReference="34" description="power lost to the friction torques, their sum times the speed (motor)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor.P_loss" valueReference="35" description="power dissipated in motor" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor_drain.q" valueReference="36" description="flow from a to b (motor_drain)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor_drain.P_loss" valueReference="37" description="power dissipated in motor_drain" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="flywheel.speed" valueReference="38" description="shaft speed (flywheel)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="flywheel.P_loss" valueReference="39" description="power dissipated in flywheel" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="boost.q" valueReference="40" description="net flow from a to b (geometric flow minus leakage) (boost)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost.q_leak" valueReference="41" description="total leakage from b back to a (boost)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque" valueReference="42" description="torque the unit takes from its shaft (negative when it drives the shaft) (boost)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="boost.speed" valueReference="43" description="shaft speed (boost)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost.P_hyd" valueReference="44" description="hydraulic power q (p_b - p_a) delivered (boost)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="boost.P_shaft" valueReference="45" description="mechanical power torque * speed taken from the shaft (boost)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="boost.P_leak" valueReference="46" description="power lost to leakage, q_leak (p_b - p_a) (boost)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="boost.P_friction" valueReference="47" description="power lost to the friction torques, their sum times the speed (boost)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="boost.P_loss" valueReference="48" description="power dissipated in boost" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="boost_relief.q" valueReference="49" description="flow from a to b (boost_relief)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost_relief.P_loss" valueReference="50" description="power dissipated in boost_relief" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_1.q" valueReference="51" description="flow from a to b (makeup_1)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_1.P_loss" valueReference="52" description="power dissipated in makeup_1" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_2.q" valueReference="53" description="flow from a to b (makeup_2)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_2.P_loss" valueReference="54" description="power dissipated in makeup_2" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_1.q" valueReference="55" description="flow from a to b (relief_check_1)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_1.P_loss" valueReference="56" description="power dissipated in relief_check_1" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_2.q" valueReference="57" description="flow from a to b (relief_check_2)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_2.P_loss" valueReference="58" description="power dissipated in relief_check_2" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="cross_relief.q" valueReference="59" description="flow from a to b (cross_relief)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="cross_relief.P_loss" valueReference="60" description="power dissipated in cross_relief" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="tank.P_loss" valueReference="61" description="power dissipated in tank" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.enabled" valueReference="62" description="integrates the energy counters energy.E_* (and so E_stored and eta_cycle); the powers and losses are outputs either way" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="energy.P_supplied" valueReference="63" description="power the drives supply (negative: regenerating)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.P_delivered" valueReference="64" description="power delivered to external loads (negative: the loads drive)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.P_loss" valueReference="65" description="power dissipated in all components" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_stored" valueReference="66" description="energy stored since the start (kinetic, height, gas, oil): supplied - regenerated - delivered + assisted - loss (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.eta_cycle" valueReference="67" description="cycle efficiency: (E_delivered + E_regenerated) / (E_supplied + E_assisted), useful out over in for resistive and assistive phases (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_supplied" valueReference="68" description="energy the drives supplied while motoring (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_regenerated" valueReference="69" description="energy the drives took back while regenerating (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_delivered" valueReference="70" description="energy delivered to external loads (resistive phases) (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_assisted" valueReference="71" description="energy external loads gave to the plant (assistive phases) (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_loss" valueReference="72" description="energy dissipated in the components (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="pump.D" valueReference="73" description="geometric displacement per revolution" causality="parameter" variability="fixed">
      <Real unit="m3/rev" start="1.055e-5" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar.enabled" valueReference="74" description="switches on the effect of pump: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar.K" valueReference="75" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="1.48167e-11" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar.q" valueReference="76" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar.q_visc" valueReference="77" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar_mu.enabled" valueReference="78" description="switches on the effect of pump: laminar leakage K_mu dp / mu, growing as the oil thins with temperature" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar_mu.K_mu" valueReference="79" description="leakage coefficient times the dynamic viscosity" causality="parameter" variability="tunable">
      <Real unit="m3" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar_mu.q" valueReference="80" description="laminar leakage K_mu dp / mu, growing as the oil thins with temperature (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_turbulent.enabled" valueReference="81" description="switches on the effect of pump: turbulent (square-root) leakage K_t dp / sqrt(|dp| + dp_s) across the unit" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_turbulent.K_t" valueReference="82" description="turbulent leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa0.5)" start="0.0" min="0.0" max="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_turbulent.dp_s" valueReference="83" description="pressure below which the square root becomes linear" causality="parameter" variability="tunable">
      <Real unit="Pa" start="10000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_turbulent.q" valueReference="84" description="turbulent (square-root) leakage K_t dp / sqrt(|dp| + dp_s) across the unit (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_speed.enabled" valueReference="85" description="switches on the effect of pump: speed-dependent leakage C |w| dp across the unit" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_speed.C" valueReference="86" description="leakage coefficient per unit of shaft speed" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa.rad/s)" start="0.0" min="0.0" max="1e-9"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_speed.q" valueReference="87" description="speed-dependent leakage C |w| dp across the unit (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_regression.enabled" valueReference="88" description="switches on the effect of pump: the thesis&apos;s regression alpha0 + beta1 |dp| + beta2 sqrt|dp| + beta3 ln T, clipped at 0, from the high port to the low one" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_regression.alpha0" valueReference="89" description="intercept" causality="parameter" variability="tunable">
      <Real unit="m3/s" start="0.0" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_regression.beta1" valueReference="90" description="coefficient of |dp|" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="-1e-6" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_regression.beta2" valueReference="91" description="coefficient of sqrt(|dp|)" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa0.5)" start="0.0" min="-0.001" max="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_regression.beta3" valueReference="92" description="coefficient of ln(T / 1 K)" causality="parameter" variability="tunable">
      <Real unit="m3/s" start="0.0" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_regression.dp_s" valueReference="93" description="pressure over which the leakage changes direction" causality="parameter" variability="tunable">
      <Real unit="Pa" start="10000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_regression.q" valueReference="94" description="the thesis&apos;s regression alpha0 + beta1 |dp| + beta2 sqrt|dp| + beta3 ln T, clipped at 0, from the high port to the low one (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_motoring.enabled" valueReference="95" description="switches on the effect of pump: two-quadrant pumping: where the pressure would drive the unit as a motor (w dp &lt; 0) it bypasses K_m dp, opening over the motoring speed w_c" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_motoring.K_m" valueReference="96" description="bypass coefficient of the unit driven as a motor" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_motoring.w_c" valueReference="97" description="motoring speed over which the bypass opens" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="2.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_motoring.q" valueReference="98" description="two-quadrant pumping: where the pressure would drive the unit as a motor (w dp &lt; 0) it bypasses K_m dp, opening over the motoring speed w_c (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous.enabled" valueReference="99" description="switches on the effect of pump: viscous friction torque B w" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous.B" valueReference="100" description="viscous friction coefficient" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous.T" valueReference="101" description="viscous friction torque B w (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous.T_visc" valueReference="102" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous_mu.enabled" valueReference="103" description="switches on the effect of pump: viscous friction torque K_v mu w, proportional to the oil&apos;s dynamic viscosity" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous_mu.K_v" valueReference="104" description="viscous loss per viscosity (torque / (mu w))" causality="parameter" variability="tunable">
      <Real unit="m3" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous_mu.T" valueReference="105" description="viscous friction torque K_v mu w, proportional to the oil&apos;s dynamic viscosity (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_coulomb.enabled" valueReference="106" description="switches on the effect of pump: Coulomb friction torque T_c tanh(w / w_c)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_coulomb.T_c" valueReference="107" description="Coulomb friction torque" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_coulomb.w_c" valueReference="108" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_coulomb.T" valueReference="109" description="Coulomb friction torque T_c tanh(w / w_c) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_stribeck.enabled" valueReference="110" description="switches on the effect of pump: Stribeck breakaway torque T_s exp(-(w/w_s)^2) tanh(w / w_c) on top of Coulomb" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_stribeck.T_s" valueReference="111" description="breakaway torque above Coulomb" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_stribeck.w_s" valueReference="112" description="Stribeck speed" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="5.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_stribeck.w_c" valueReference="113" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="0.5" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_stribeck.T" valueReference="114" description="Stribeck breakaway torque T_s exp(-(w/w_s)^2) tanh(w / w_c) on top of Coulomb (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure.enabled" valueReference="115" description="switches on the effect of pump: friction torque proportional to the pressure load, c_p D |dp| tanh(w / w_c): a fraction of the unit&apos;s ideal torque" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure.c_p" valueReference="116" description="friction torque as a fraction of the ideal torque D |dp|" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure.w_c" valueReference="117" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure.T" valueReference="118" description="friction torque proportional to the pressure load, c_p D |dp| tanh(w / w_c): a fraction of the unit&apos;s ideal torque (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure_abs.enabled" valueReference="119" description="switches on the effect of pump: friction torque proportional to the pressure difference, K_m |dp| tanh(w / w_c) (K_m = c_p D)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure_abs.K_m" valueReference="120" description="torque per pressure difference" causality="parameter" variability="tunable">
      <Real unit="m3/rad" start="0.0" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure_abs.w_c" valueReference="121" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure_abs.T" valueReference="122" description="friction torque proportional to the pressure difference, K_m |dp| tanh(w / w_c) (K_m = c_p D) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_hydrodynamic.enabled" valueReference="123" description="switches on the effect of pump: hydrodynamic (churning) torque K_h w |w|" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_hydrodynamic.K_h" valueReference="124" description="torque per speed squared" causality="parameter" variability="tunable">
      <Real unit="N.m.s2/rad2" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_hydrodynamic.T" valueReference="125" description="hydrodynamic (churning) torque K_h w |w| (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.enabled" valueReference="126" description="switches on the effect of pump: leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.K" valueReference="127" description="leakage coefficient the slopes are relative to" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s0" valueReference="128" description="slope relative to the magnitude, from this knot on at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s1" valueReference="129" description="slope relative to the magnitude, from this knot on at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s2" valueReference="130" description="slope relative to the magnitude, from this knot on at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s3" valueReference="131" description="slope relative to the magnitude, from this knot on at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s4" valueReference="132" description="slope relative to the magnitude, from this knot on at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s5" valueReference="133" description="slope relative to the magnitude, from this knot on at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s6" valueReference="134" description="slope relative to the magnitude, from this knot on at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s7" valueReference="135" description="slope relative to the magnitude, from this knot on at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.dp_span" valueReference="136" description="pressure difference of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="Pa" start="20000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.q" valueReference="137" description="leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2 (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.enabled" valueReference="138" description="switches on the effect of pump: friction torque over the shaft&apos;s speed, T_0 tanh(w / w_c) L(|w|), L piecewise linear through s0..s7 at the knots w_span (k/7)^2" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.T_0" valueReference="139" description="torque scale of the curve" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s0" valueReference="140" description="level relative to the magnitude at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s1" valueReference="141" description="level relative to the magnitude at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s2" valueReference="142" description="level relative to the magnitude at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s3" valueReference="143" description="level relative to the magnitude at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s4" valueReference="144" description="level relative to the magnitude at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s5" valueReference="145" description="level relative to the magnitude at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s6" valueReference="146" description="level relative to the magnitude at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s7" valueReference="147" description="level relative to the magnitude at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.w_span" valueReference="148" description="speed of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="300.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.w_c" valueReference="149" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.T" valueReference="150" description="friction torque over the shaft&apos;s speed, T_0 tanh(w / w_c) L(|w|), L piecewise linear through s0..s7 at the knots w_span (k/7)^2 (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_drain.K" valueReference="151" description="leakage coefficient" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="1e-13" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="motor.D" valueReference="152" description="geometric displacement per revolution" causality="parameter" variability="fixed">
      <Real unit="m3/rev" start="1.055e-5" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_laminar.enabled" valueReference="153" description="switches on the effect of motor: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_laminar.K" valueReference="154" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="9.25e-12" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_laminar.q" valueReference="155" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_laminar.q_visc" valueReference="156" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_coulomb.enabled" valueReference="157" description="switches on the effect of motor: Coulomb friction torque T_c tanh(w / w_c)" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_coulomb.T_c" valueReference="158" description="Coulomb friction torque" causality="parameter" variability="tunable">
      <Real unit="N.m" start="1.691" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_coulomb.w_c" valueReference="159" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_coulomb.T" valueReference="160" description="Coulomb friction torque T_c tanh(w / w_c) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_pressure_abs.enabled" valueReference="161" description="switches on the effect of motor: friction torque proportional to the pressure difference, K_m |dp| tanh(w / w_c) (K_m = c_p D)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_pressure_abs.K_m" valueReference="162" description="torque per pressure difference" causality="parameter" variability="tunable">
      <Real unit="m3/rad" start="1e-8" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_pressure_abs.w_c" valueReference="163" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_pressure_abs.T" valueReference="164" description="friction torque proportional to the pressure difference, K_m |dp| tanh(w / w_c) (K_m = c_p D) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_viscous_mu.enabled" valueReference="165" description="switches on the effect of motor: viscous friction torque K_v mu w, proportional to the oil&apos;s dynamic viscosity" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_viscous_mu.K_v" valueReference="166" description="viscous loss per viscosity (torque / (mu w))" causality="parameter" variability="tunable">
      <Real unit="m3" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_viscous_mu.T" valueReference="167" description="viscous friction torque K_v mu w, proportional to the oil&apos;s dynamic viscosity (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_hydrodynamic.enabled" valueReference="168" description="switches on the effect of motor: hydrodynamic (churning) torque K_h w |w|" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_hydrodynamic.K_h" valueReference="169" description="torque per speed squared" causality="parameter" variability="tunable">
      <Real unit="N.m.s2/rad2" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_hydrodynamic.T" valueReference="170" description="hydrodynamic (churning) torque K_h w |w| (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_laminar_mu.enabled" valueReference="171" description="switches on the effect of motor: laminar leakage K_mu dp / mu, growing as the oil thins with temperature" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_laminar_mu.K_mu" valueReference="172" description="leakage coefficient times the dynamic viscosity" causality="parameter" variability="tunable">
      <Real unit="m3" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_laminar_mu.q" valueReference="173" description="laminar leakage K_mu dp / mu, growing as the oil thins with temperature (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_turbulent.enabled" valueReference="174" description="switches on the effect of motor: turbulent (square-root) leakage K_t dp / sqrt(|dp| + dp_s) across the unit" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_turbulent.K_t" valueReference="175" description="turbulent leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa0.5)" start="0.0" min="0.0" max="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_turbulent.dp_s" valueReference="176" description="pressure below which the square root becomes linear" causality="parameter" variability="tunable">
      <Real unit="Pa" start="10000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_turbulent.q" valueReference="177" description="turbulent (square-root) leakage K_t dp / sqrt(|dp| + dp_s) across the unit (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_speed.enabled" valueReference="178" description="switches on the effect of motor: speed-dependent leakage C |w| dp across the unit" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_speed.C" valueReference="179" description="leakage coefficient per unit of shaft speed" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa.rad/s)" start="0.0" min="0.0" max="1e-9"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_speed.q" valueReference="180" description="speed-dependent leakage C |w| dp across the unit (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_regression.enabled" valueReference="181" description="switches on the effect of motor: the thesis&apos;s regression alpha0 + beta1 |dp| + beta2 sqrt|dp| + beta3 ln T, clipped at 0, from the high port to the low one" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_regression.alpha0" valueReference="182" description="intercept" causality="parameter" variability="tunable">
      <Real unit="m3/s" start="0.0" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_regression.beta1" valueReference="183" description="coefficient of |dp|" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="-1e-6" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_regression.beta2" valueReference="184" description="coefficient of sqrt(|dp|)" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa0.5)" start="0.0" min="-0.001" max="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_regression.beta3" valueReference="185" description="coefficient of ln(T / 1 K)" causality="parameter" variability="tunable">
      <Real unit="m3/s" start="0.0" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_regression.dp_s" valueReference="186" description="pressure over which the leakage changes direction" causality="parameter" variability="tunable">
      <Real unit="Pa" start="10000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_regression.q" valueReference="187" description="the thesis&apos;s regression alpha0 + beta1 |dp| + beta2 sqrt|dp| + beta3 ln T, clipped at 0, from the high port to the low one (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_motoring.enabled" valueReference="188" description="switches on the effect of motor: two-quadrant pumping: where the pressure would drive the unit as a motor (w dp &lt; 0) it bypasses K_m dp, opening over the motoring speed w_c" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_motoring.K_m" valueReference="189" description="bypass coefficient of the unit driven as a motor" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_motoring.w_c" valueReference="190" description="motoring speed over which the bypass opens" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="2.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_motoring.q" valueReference="191" description="two-quadrant pumping: where the pressure would drive the unit as a motor (w dp &lt; 0) it bypasses K_m dp, opening over the motoring speed w_c (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_viscous.enabled" valueReference="192" description="switches on the effect of motor: viscous friction torque B w" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_viscous.B" valueReference="193" description="viscous friction coefficient" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_viscous.T" valueReference="194" description="viscous friction torque B w (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_viscous.T_visc" valueReference="195" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_stribeck.enabled" valueReference="196" description="switches on the effect of motor: Stribeck breakaway torque T_s exp(-(w/w_s)^2) tanh(w / w_c) on top of Coulomb" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_stribeck.T_s" valueReference="197" description="breakaway torque above Coulomb" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_stribeck.w_s" valueReference="198" description="Stribeck speed" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="5.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_stribeck.w_c" valueReference="199" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="0.5" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_stribeck.T" valueReference="200" description="Stribeck breakaway torque T_s exp(-(w/w_s)^2) tanh(w / w_c) on top of Coulomb (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_pressure.enabled" valueReference="201" description="switches on the effect of motor: friction torque proportional to the pressure load, c_p D |dp| tanh(w / w_c): a fraction of the unit&apos;s ideal torque" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_pressure.c_p" valueReference="202" description="friction torque as a fraction of the ideal torque D |dp|" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_pressure.w_c" valueReference="203" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_pressure.T" valueReference="204" description="friction torque proportional to the pressure load, c_p D |dp| tanh(w / w_c): a fraction of the unit&apos;s ideal torque (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_table.enabled" valueReference="205" description="switches on the effect of motor: leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_table.K" valueReference="206" description="leakage coefficient the slopes are relative to" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_table.s0" valueReference="207" description="slope relative to the magnitude, from this knot on at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_table.s1" valueReference="208" description="slope relative to the magnitude, from this knot on at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_table.s2" valueReference="209" description="slope relative to the magnitude, from this knot on at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_table.s3" valueReference="210" description="slope relative to the magnitude, from this knot on at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_table.s4" valueReference="211" description="slope relative to the magnitude, from this knot on at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_table.s5" valueReference="212" description="slope relative to the magnitude, from this knot on at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_table.s6" valueReference="213" description="slope relative to the magnitude, from this knot on at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_table.s7" valueReference="214" description="slope relative to the magnitude, from this knot on at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_table.dp_span" valueReference="215" description="pressure difference of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="Pa" start="20000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_table.q" valueReference="216" description="leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2 (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.enabled" valueReference="217" description="switches on the effect of motor: friction torque over the shaft&apos;s speed, T_0 tanh(w / w_c) L(|w|), L piecewise linear through s0..s7 at the knots w_span (k/7)^2" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.T_0" valueReference="218" description="torque scale of the curve" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.s0" valueReference="219" description="level relative to the magnitude at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.s1" valueReference="220" description="level relative to the magnitude at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.s2" valueReference="221" description="level relative to the magnitude at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.s3" valueReference="222" description="level relative to the magnitude at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.s4" valueReference="223" description="level relative to the magnitude at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.s5" valueReference="224" description="level relative to the magnitude at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.s6" valueReference="225" description="level relative to the magnitude at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.s7" valueReference="226" description="level relative to the magnitude at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.w_span" valueReference="227" description="speed of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="300.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.w_c" valueReference="228" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_loss_table.T" valueReference="229" description="friction torque over the shaft&apos;s speed, T_0 tanh(w / w_c) L(|w|), L piecewise linear through s0..s7 at the knots w_span (k/7)^2 (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor_drain.K" valueReference="230" description="leakage coefficient" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="1e-13" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="flywheel.J" valueReference="231" description="moment of inertia" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.1635" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="flywheel.B" valueReference="232" description="viscous loss" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.D" valueReference="233" description="geometric displacement per revolution" causality="parameter" variability="fixed">
      <Real unit="m3/rev" start="1.76e-6" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_laminar.enabled" valueReference="234" description="switches on the effect of boost: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_laminar.K" valueReference="235" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_laminar.q" valueReference="236" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_laminar.q_visc" valueReference="237" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_laminar_mu.enabled" valueReference="238" description="switches on the effect of boost: laminar leakage K_mu dp / mu, growing as the oil thins with temperature" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_laminar_mu.K_mu" valueReference="239" description="leakage coefficient times the dynamic viscosity" causality="parameter" variability="tunable">
      <Real unit="m3" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_laminar_mu.q" valueReference="240" description="laminar leakage K_mu dp / mu, growing as the oil thins with temperature (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_turbulent.enabled" valueReference="241" description="switches on the effect of boost: turbulent (square-root) leakage K_t dp / sqrt(|dp| + dp_s) across the unit" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_turbulent.K_t" valueReference="242" description="turbulent leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa0.5)" start="0.0" min="0.0" max="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_turbulent.dp_s" valueReference="243" description="pressure below which the square root becomes linear" causality="parameter" variability="tunable">
      <Real unit="Pa" start="10000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_turbulent.q" valueReference="244" description="turbulent (square-root) leakage K_t dp / sqrt(|dp| + dp_s) across the unit (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_speed.enabled" valueReference="245" description="switches on the effect of boost: speed-dependent leakage C |w| dp across the unit" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_speed.C" valueReference="246" description="leakage coefficient per unit of shaft speed" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa.rad/s)" start="0.0" min="0.0" max="1e-9"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_speed.q" valueReference="247" description="speed-dependent leakage C |w| dp across the unit (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_regression.enabled" valueReference="248" description="switches on the effect of boost: the thesis&apos;s regression alpha0 + beta1 |dp| + beta2 sqrt|dp| + beta3 ln T, clipped at 0, from the high port to the low one" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_regression.alpha0" valueReference="249" description="intercept" causality="parameter" variability="tunable">
      <Real unit="m3/s" start="0.0" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_regression.beta1" valueReference="250" description="coefficient of |dp|" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="-1e-6" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_regression.beta2" valueReference="251" description="coefficient of sqrt(|dp|)" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa0.5)" start="0.0" min="-0.001" max="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_regression.beta3" valueReference="252" description="coefficient of ln(T / 1 K)" causality="parameter" variability="tunable">
      <Real unit="m3/s" start="0.0" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_regression.dp_s" valueReference="253" description="pressure over which the leakage changes direction" causality="parameter" variability="tunable">
      <Real unit="Pa" start="10000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_regression.q" valueReference="254" description="the thesis&apos;s regression alpha0 + beta1 |dp| + beta2 sqrt|dp| + beta3 ln T, clipped at 0, from the high port to the low one (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_motoring.enabled" valueReference="255" description="switches on the effect of boost: two-quadrant pumping: where the pressure would drive the unit as a motor (w dp &lt; 0) it bypasses K_m dp, opening over the motoring speed w_c" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_motoring.K_m" valueReference="256" description="bypass coefficient of the unit driven as a motor" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_motoring.w_c" valueReference="257" description="motoring speed over which the bypass opens" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="2.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_motoring.q" valueReference="258" description="two-quadrant pumping: where the pressure would drive the unit as a motor (w dp &lt; 0) it bypasses K_m dp, opening over the motoring speed w_c (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_viscous.enabled" valueReference="259" description="switches on the effect of boost: viscous friction torque B w" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_viscous.B" valueReference="260" description="viscous friction coefficient" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_viscous.T" valueReference="261" description="viscous friction torque B w (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_viscous.T_visc" valueReference="262" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_viscous_mu.enabled" valueReference="263" description="switches on the effect of boost: viscous friction torque K_v mu w, proportional to the oil&apos;s dynamic viscosity" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_viscous_mu.K_v" valueReference="264" description="viscous loss per viscosity (torque / (mu w))" causality="parameter" variability="tunable">
      <Real unit="m3" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_viscous_mu.T" valueReference="265" description="viscous friction torque K_v mu w, proportional to the oil&apos;s dynamic viscosity (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_coulomb.enabled" valueReference="266" description="switches on the effect of boost: Coulomb friction torque T_c tanh(w / w_c)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_coulomb.T_c" valueReference="267" description="Coulomb friction torque" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_coulomb.w_c" valueReference="268" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_coulomb.T" valueReference="269" description="Coulomb friction torque T_c tanh(w / w_c) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_stribeck.enabled" valueReference="270" description="switches on the effect of boost: Stribeck breakaway torque T_s exp(-(w/w_s)^2) tanh(w / w_c) on top of Coulomb" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_stribeck.T_s" valueReference="271" description="breakaway torque above Coulomb" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_stribeck.w_s" valueReference="272" description="Stribeck speed" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="5.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_stribeck.w_c" valueReference="273" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="0.5" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_stribeck.T" valueReference="274" description="Stribeck breakaway torque T_s exp(-(w/w_s)^2) tanh(w / w_c) on top of Coulomb (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_pressure.enabled" valueReference="275" description="switches on the effect of boost: friction torque proportional to the pressure load, c_p D |dp| tanh(w / w_c): a fraction of the unit&apos;s ideal torque" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_pressure.c_p" valueReference="276" description="friction torque as a fraction of the ideal torque D |dp|" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_pressure.w_c" valueReference="277" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_pressure.T" valueReference="278" description="friction torque proportional to the pressure load, c_p D |dp| tanh(w / w_c): a fraction of the unit&apos;s ideal torque (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_pressure_abs.enabled" valueReference="279" description="switches on the effect of boost: friction torque proportional to the pressure difference, K_m |dp| tanh(w / w_c) (K_m = c_p D)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_pressure_abs.K_m" valueReference="280" description="torque per pressure difference" causality="parameter" variability="tunable">
      <Real unit="m3/rad" start="0.0" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_pressure_abs.w_c" valueReference="281" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_pressure_abs.T" valueReference="282" description="friction torque proportional to the pressure difference, K_m |dp| tanh(w / w_c) (K_m = c_p D) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_hydrodynamic.enabled" valueReference="283" description="switches on the effect of boost: hydrodynamic (churning) torque K_h w |w|" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_hydrodynamic.K_h" valueReference="284" description="torque per speed squared" causality="parameter" variability="tunable">
      <Real unit="N.m.s2/rad2" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_hydrodynamic.T" valueReference="285" description="hydrodynamic (churning) torque K_h w |w| (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_table.enabled" valueReference="286" description="switches on the effect of boost: leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_table.K" valueReference="287" description="leakage coefficient the slopes are relative to" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_table.s0" valueReference="288" description="slope relative to the magnitude, from this knot on at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_table.s1" valueReference="289" description="slope relative to the magnitude, from this knot on at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_table.s2" valueReference="290" description="slope relative to the magnitude, from this knot on at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_table.s3" valueReference="291" description="slope relative to the magnitude, from this knot on at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_table.s4" valueReference="292" description="slope relative to the magnitude, from this knot on at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_table.s5" valueReference="293" description="slope relative to the magnitude, from this knot on at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_table.s6" valueReference="294" description="slope relative to the magnitude, from this knot on at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_table.s7" valueReference="295" description="slope relative to the magnitude, from this knot on at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_table.dp_span" valueReference="296" description="pressure difference of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="Pa" start="20000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.leak_table.q" valueReference="297" description="leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2 (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.enabled" valueReference="298" description="switches on the effect of boost: friction torque over the shaft&apos;s speed, T_0 tanh(w / w_c) L(|w|), L piecewise linear through s0..s7 at the knots w_span (k/7)^2" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.T_0" valueReference="299" description="torque scale of the curve" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.s0" valueReference="300" description="level relative to the magnitude at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.s1" valueReference="301" description="level relative to the magnitude at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.s2" valueReference="302" description="level relative to the magnitude at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.s3" valueReference="303" description="level relative to the magnitude at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.s4" valueReference="304" description="level relative to the magnitude at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.s5" valueReference="305" description="level relative to the magnitude at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.s6" valueReference="306" description="level relative to the magnitude at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.s7" valueReference="307" description="level relative to the magnitude at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.w_span" valueReference="308" description="speed of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="300.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.w_c" valueReference="309" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque_loss_table.T" valueReference="310" description="friction torque over the shaft&apos;s speed, T_0 tanh(w / w_c) L(|w|), L piecewise linear through s0..s7 at the knots w_span (k/7)^2 (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="boost_relief.p_set" valueReference="311" description="setting (pressure difference)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="1000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost_relief.gain" valueReference="312" description="flow gain above the setting" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="boost_relief.leak_laminar.enabled" valueReference="313" description="switches on the effect of boost_relief: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boost_relief.leak_laminar.K" valueReference="314" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="boost_relief.leak_laminar.q" valueReference="315" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost_relief.leak_laminar.q_visc" valueReference="316" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_1.p_crack" valueReference="317" description="cracking pressure difference" causality="parameter" variability="fixed">
      <Real unit="Pa" start="34500.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_1.gain" valueReference="318" description="flow gain above cracking" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_1.leak_laminar.enabled" valueReference="319" description="switches on the effect of makeup_1: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_1.leak_laminar.K" valueReference="320" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_1.leak_laminar.q" valueReference="321" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_1.leak_laminar.q_visc" valueReference="322" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_2.p_crack" valueReference="323" description="cracking pressure difference" causality="parameter" variability="fixed">
      <Real unit="Pa" start="34500.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_2.gain" valueReference="324" description="flow gain above cracking" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_2.leak_laminar.enabled" valueReference="325" description="switches on the effect of makeup_2: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_2.leak_laminar.K" valueReference="326" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_2.leak_laminar.q" valueReference="327" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_2.leak_laminar.q_visc" valueReference="328" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_1.p_crack" valueReference="329" description="cracking pressure difference" causality="parameter" variability="fixed">
      <Real unit="Pa" start="34500.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_1.gain" valueReference="330" description="flow gain above cracking" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_1.leak_laminar.enabled" valueReference="331" description="switches on the effect of relief_check_1: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_1.leak_laminar.K" valueReference="332" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_1.leak_laminar.q" valueReference="333" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_1.leak_laminar.q_visc" valueReference="334" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_2.p_crack" valueReference="335" description="cracking pressure difference" causality="parameter" variability="fixed">
      <Real unit="Pa" start="34500.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_2.gain" valueReference="336" description="flow gain above cracking" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_2.leak_laminar.enabled" valueReference="337" description="switches on the effect of relief_check_2: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_2.leak_laminar.K" valueReference="338" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_2.leak_laminar.q" valueReference="339" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_2.leak_laminar.q_visc" valueReference="340" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="cross_relief.p_set" valueReference="341" description="setting (pressure difference)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="7500000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cross_relief.gain" valueReference="342" description="flow gain above the setting" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="cross_relief.leak_laminar.enabled" valueReference="343" description="switches on the effect of cross_relief: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="cross_relief.leak_laminar.K" valueReference="344" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="cross_relief.leak_laminar.q" valueReference="345" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="cross_relief.leak_laminar.q_visc" valueReference="346" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="tank.p" valueReference="347" description="absolute pressure of the reservoir" causality="parameter" variability="fixed">
      <Real unit="Pa" start="100000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.p0" valueReference="348" description="initial absolute pressure of node P1" causality="parameter" variability="fixed">
      <Real unit="Pa" start="1100000.0" min="1000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.p0" valueReference="349" description="initial absolute pressure of node P2" causality="parameter" variability="fixed">
      <Real unit="Pa" start="1100000.0" min="1000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="charge.p0" valueReference="350" description="initial absolute pressure of node charge" causality="parameter" variability="fixed">
      <Real unit="Pa" start="1100000.0" min="1000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="relief_line.p0" valueReference="351" description="initial absolute pressure of node relief_line" causality="parameter" variability="fixed">
      <Real unit="Pa" start="1100000.0" min="1000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.beta_oil" valueReference="352" description="bulk modulus of the oil without air" causality="parameter" variability="tunable">
      <Real unit="Pa" start="1500000000.0" min="10000000.0" max="10000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.density" valueReference="353" description="oil density at the reference temperature" causality="parameter" variability="tunable">
      <Real unit="kg/m3" start="875.2" min="500.0" max="2000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.expansion" valueReference="354" description="volumetric thermal expansion of the oil" causality="parameter" variability="tunable">
      <Real unit="1/K" start="0.0007" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.temperature" valueReference="355" description="reference temperature: the oil&apos;s, unless it heats, and the one at which the viscosity-dependent coefficients hold" causality="parameter" variability="tunable">
      <Real unit="K" start="313.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.nu_1" valueReference="356" description="kinematic viscosity at T_1 (ASTM D341 through two points)" causality="parameter" variability="tunable">
      <Real unit="m2/s" start="3.2e-5" min="1e-6" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.T_1" valueReference="357" description="temperature of nu_1" causality="parameter" variability="tunable">
      <Real unit="K" start="313.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.nu_2" valueReference="358" description="kinematic viscosity at T_2" causality="parameter" variability="tunable">
      <Real unit="m2/s" start="6.3e-6" min="1e-6" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.T_2" valueReference="359" description="temperature of nu_2" causality="parameter" variability="tunable">
      <Real unit="K" start="373.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.entrained_air.enabled" valueReference="360" description="switches on the effect of the oil: entrained air in the oil (Nykanen bulk modulus, floored at 1e-3 beta_oil)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.entrained_air.X0" valueReference="361" description="volume fraction of free air at p_ref" causality="parameter" variability="tunable">
      <Real unit="1" start="0.02" min="0.0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.entrained_air.n_air" valueReference="362" description="polytropic exponent of the air" causality="parameter" variability="tunable">
      <Real unit="1" start="1.4" min="1.0" max="1.67"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.entrained_air.p_ref" valueReference="363" description="absolute pressure at which X0 is given" causality="parameter" variability="tunable">
      <Real unit="Pa" start="100000.0" min="10000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.enabled" valueReference="364" description="switches on the effect of the oil: oil heated by the plant&apos;s losses: C dT/dt = P_loss - (T - T_sur)/R_th; it thins (ASTM D341)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.inv_C" valueReference="365" description="inverse heat capacity 1/C of the oil and the parts it heats (0: the oil keeps T0)" causality="parameter" variability="tunable">
      <Real unit="K/J" start="0.005" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.R_th" valueReference="366" description="thermal resistance from the oil to the surroundings" causality="parameter" variability="tunable">
      <Real unit="K/W" start="1.0" min="0.0001" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.T_sur" valueReference="367" description="temperature of the surroundings" causality="parameter" variability="tunable">
      <Real unit="K" start="313.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.T0" valueReference="368" description="initial oil temperature" causality="parameter" variability="tunable">
      <Real unit="K" start="313.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.T" valueReference="369" description="oil temperature (its initial value while the heating effect is off)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.P_shed" valueReference="370" description="heat the oil sheds to the surroundings (0 while the heating effect is off)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="solver.rtol" valueReference="371" description="relative tolerance of the embedded integrator, used unless fmi2SetupExperiment defines one" causality="parameter" variability="fixed">
      <Real unit="1" start="1e-6" min="1e-12" max="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="motor_shaft.w" valueReference="372" description="speed of motor_shaft (a state)" causality="local" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(P1.p)" valueReference="373" description="rate of change of P1.p" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="4"/>
    </ScalarVariable>
    <ScalarVariable name="der(P2.p)" valueReference="374" description="rate of change of P2.p" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="5"/>
    </ScalarVariable>
    <ScalarVariable name="der(charge.p)" valueReference="375" description="rate of change of charge.p" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="6"/>
    </ScalarVariable>
    <ScalarVariable name="der(relief_line.p)" valueReference="376" description="rate of change of relief_line.p" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="7"/>
    </ScalarVariable>
    <ScalarVariable name="der(motor_shaft.w)" valueReference="377" description="rate of change of motor_shaft.w" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="373"/>
    </ScalarVariable>
    <ScalarVariable name="der(fluid.heating.T)" valueReference="378" description="rate of change of fluid.heating.T" causality="local" variability="continuous">
      <Real unit="K/s" derivative="370"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_supplied)" valueReference="379" description="rate of change of energy.E_supplied" causality="local" variability="continuous">
      <Real unit="W" derivative="69"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_regenerated)" valueReference="380" description="rate of change of energy.E_regenerated" causality="local" variability="continuous">
      <Real unit="W" derivative="70"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_delivered)" valueReference="381" description="rate of change of energy.E_delivered" causality="local" variability="continuous">
      <Real unit="W" derivative="71"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_assisted)" valueReference="382" description="rate of change of energy.E_assisted" causality="local" variability="continuous">
      <Real unit="W" derivative="72"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_loss)" valueReference="383" description="rate of change of energy.E_loss" causality="local" variability="continuous">
      <Real unit="W" derivative="73"/>
    </ScalarVariable>
    <ScalarVariable name="P1.p_start" valueReference="384" description="initial absolute pressure of node P1 when a run restarts from a measured state; 0: none (p0 and the plant at rest decide)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.p_start" valueReference="385" description="initial absolute pressure of node P2 when a run restarts from a measured state; 0: none (p0 and the plant at rest decide)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="charge.p_start" valueReference="386" description="initial absolute pressure of node charge when a run restarts from a measured state; 0: none (p0 and the plant at rest decide)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="relief_line.p_start" valueReference="387" description="initial absolute pressure of node relief_line when a run restarts from a measured state; 0: none (p0 and the plant at rest decide)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor_shaft.w_start" valueReference="388" description="initial speed of motor_shaft when a run restarts from a measured state (0: at rest)" causality="parameter" variability="fixed">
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
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="81"/>
      <Unknown index="85"/>
      <Unknown index="88"/>
      <Unknown index="95"/>
      <Unknown index="99"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="106"/>
      <Unknown index="110"/>
      <Unknown index="115"/>
      <Unknown index="119"/>
      <Unknown index="123"/>
      <Unknown index="126"/>
      <Unknown index="138"/>
      <Unknown index="151"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="161"/>
      <Unknown index="165"/>
      <Unknown index="168"/>
      <Unknown index="171"/>
      <Unknown index="174"/>
      <Unknown index="178"/>
      <Unknown index="181"/>
      <Unknown index="188"/>
      <Unknown index="192"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="201"/>
      <Unknown index="205"/>
      <Unknown index="217"/>
      <Unknown index="230"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="241"/>
      <Unknown index="245"/>
      <Unknown index="248"/>
      <Unknown index="255"/>
      <Unknown index="259"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="266"/>
      <Unknown index="270"/>
      <Unknown index="275"/>
      <Unknown index="279"/>
      <Unknown index="283"/>
      <Unknown index="286"/>
      <Unknown index="298"/>
      <Unknown index="311"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
    </Outputs>
    <Derivatives>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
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
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="81"/>
      <Unknown index="85"/>
      <Unknown index="88"/>
      <Unknown index="95"/>
      <Unknown index="99"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="106"/>
      <Unknown index="110"/>
      <Unknown index="115"/>
      <Unknown index="119"/>
      <Unknown index="123"/>
      <Unknown index="126"/>
      <Unknown index="138"/>
      <Unknown index="151"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="161"/>
      <Unknown index="165"/>
      <Unknown index="168"/>
      <Unknown index="171"/>
      <Unknown index="174"/>
      <Unknown index="178"/>
      <Unknown index="181"/>
      <Unknown index="188"/>
      <Unknown index="192"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="201"/>
      <Unknown index="205"/>
      <Unknown index="217"/>
      <Unknown index="230"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="241"/>
      <Unknown index="245"/>
      <Unknown index="248"/>
      <Unknown index="255"/>
      <Unknown index="259"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="266"/>
      <Unknown index="270"/>
      <Unknown index="275"/>
      <Unknown index="279"/>
      <Unknown index="283"/>
      <Unknown index="286"/>
      <Unknown index="298"/>
      <Unknown index="311"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
