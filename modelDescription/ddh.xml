<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ddh" guid="{6f21351b-50a8-97fb-74e3-057e7dd47310}" description="Direct driven hydraulics: motor, 1.5:1 reduction gearbox, gear pumps 22.8/14.4 cm3/rev, 60/30x400 cylinder with LuGre friction and a boom, switchable 0.7 l accumulator on the B line, Nykanen oil" generationTool="eha 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="8">
  <ModelExchange modelIdentifier="ddh" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="ddh" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/K">
      <BaseUnit K="-1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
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
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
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
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/Pa">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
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
        <Effect name="pump_A.leak_regression" switch="pump_A.leak_regression.enabled" magnitude="pump_A.leak_regression.alpha0" fit="pump_A.leak_regression.alpha0 pump_A.leak_regression.beta1 pump_A.leak_regression.beta2 pump_A.leak_regression.beta3"/>
        <Effect name="pump_A.leak_laminar" switch="pump_A.leak_laminar.enabled" magnitude="pump_A.leak_laminar.K" fit="pump_A.leak_laminar.K"/>
        <Effect name="pump_A.leak_laminar_mu" switch="pump_A.leak_laminar_mu.enabled" magnitude="pump_A.leak_laminar_mu.K_mu" fit="pump_A.leak_laminar_mu.K_mu"/>
        <Effect name="pump_A.leak_turbulent" switch="pump_A.leak_turbulent.enabled" magnitude="pump_A.leak_turbulent.K_t" fit="pump_A.leak_turbulent.K_t"/>
        <Effect name="pump_A.leak_speed" switch="pump_A.leak_speed.enabled" magnitude="pump_A.leak_speed.C" fit="pump_A.leak_speed.C"/>
        <Effect name="pump_A.leak_motoring" switch="pump_A.leak_motoring.enabled" magnitude="pump_A.leak_motoring.K_m" fit="pump_A.leak_motoring.K_m"/>
        <Effect name="pump_A.torque_viscous" switch="pump_A.torque_viscous.enabled" magnitude="pump_A.torque_viscous.B" fit="pump_A.torque_viscous.B"/>
        <Effect name="pump_A.torque_viscous_mu" switch="pump_A.torque_viscous_mu.enabled" magnitude="pump_A.torque_viscous_mu.K_v" fit="pump_A.torque_viscous_mu.K_v"/>
        <Effect name="pump_A.torque_coulomb" switch="pump_A.torque_coulomb.enabled" magnitude="pump_A.torque_coulomb.T_c" fit="pump_A.torque_coulomb.T_c"/>
        <Effect name="pump_A.torque_stribeck" switch="pump_A.torque_stribeck.enabled" magnitude="pump_A.torque_stribeck.T_s" fit="pump_A.torque_stribeck.T_s pump_A.torque_stribeck.w_s"/>
        <Effect name="pump_A.torque_pressure" switch="pump_A.torque_pressure.enabled" magnitude="pump_A.torque_pressure.c_p" fit="pump_A.torque_pressure.c_p"/>
        <Effect name="pump_A.torque_pressure_abs" switch="pump_A.torque_pressure_abs.enabled" magnitude="pump_A.torque_pressure_abs.K_m" fit="pump_A.torque_pressure_abs.K_m"/>
        <Effect name="pump_A.torque_hydrodynamic" switch="pump_A.torque_hydrodynamic.enabled" magnitude="pump_A.torque_hydrodynamic.K_h" fit="pump_A.torque_hydrodynamic.K_h"/>
        <Effect name="pump_A.leak_table" switch="pump_A.leak_table.enabled" magnitude="pump_A.leak_table.K" fit="pump_A.leak_table.K pump_A.leak_table.s0 pump_A.leak_table.s1 pump_A.leak_table.s2 pump_A.leak_table.s3 pump_A.leak_table.s4 pump_A.leak_table.s5 pump_A.leak_table.s6 pump_A.leak_table.s7"/>
        <Effect name="pump_A.torque_loss_table" switch="pump_A.torque_loss_table.enabled" magnitude="pump_A.torque_loss_table.T_0" fit="pump_A.torque_loss_table.T_0 pump_A.torque_loss_table.s0 pump_A.torque_loss_table.s1 pump_A.torque_loss_table.s2 pump_A.torque_loss_table.s3 pump_A.torque_loss_table.s4 pump_A.torque_loss_table.s5 pump_A.torque_loss_table.s6 pump_A.torque_loss_table.s7 pump_A.torque_loss_table.r0 pump_A.torque_loss_table.r1 pump_A.torque_loss_table.r2 pump_A.torque_loss_table.r3 pump_A.torque_loss_table.r4 pump_A.torque_loss_table.r5 pump_A.torque_loss_table.r6 pump_A.torque_loss_table.r7"/>
        <Effect name="pump_B.leak_regression" switch="pump_B.leak_regression.enabled" magnitude="pump_B.leak_regression.alpha0" fit="pump_B.leak_regression.alpha0 pump_B.leak_regression.beta1 pump_B.leak_regression.beta2 pump_B.leak_regression.beta3"/>
        <Effect name="pump_B.leak_laminar" switch="pump_B.leak_laminar.enabled" magnitude="pump_B.leak_laminar.K" fit="pump_B.leak_laminar.K"/>
        <Effect name="pump_B.leak_laminar_mu" switch="pump_B.leak_laminar_mu.enabled" magnitude="pump_B.leak_laminar_mu.K_mu" fit="pump_B.leak_laminar_mu.K_mu"/>
        <Effect name="pump_B.leak_turbulent" switch="pump_B.leak_turbulent.enabled" magnitude="pump_B.leak_turbulent.K_t" fit="pump_B.leak_turbulent.K_t"/>
        <Effect name="pump_B.leak_speed" switch="pump_B.leak_speed.enabled" magnitude="pump_B.leak_speed.C" fit="pump_B.leak_speed.C"/>
        <Effect name="pump_B.leak_motoring" switch="pump_B.leak_motoring.enabled" magnitude="pump_B.leak_motoring.K_m" fit="pump_B.leak_motoring.K_m"/>
        <Effect name="pump_B.torque_viscous" switch="pump_B.torque_viscous.enabled" magnitude="pump_B.torque_viscous.B" fit="pump_B.torque_viscous.B"/>
        <Effect name="pump_B.torque_viscous_mu" switch="pump_B.torque_viscous_mu.enabled" magnitude="pump_B.torque_viscous_mu.K_v" fit="pump_B.torque_viscous_mu.K_v"/>
        <Effect name="pump_B.torque_coulomb" switch="pump_B.torque_coulomb.enabled" magnitude="pump_B.torque_coulomb.T_c" fit="pump_B.torque_coulomb.T_c"/>
        <Effect name="pump_B.torque_stribeck" switch="pump_B.torque_stribeck.enabled" magnitude="pump_B.torque_stribeck.T_s" fit="pump_B.torque_stribeck.T_s pump_B.torque_stribeck.w_s"/>
        <Effect name="pump_B.torque_pressure" switch="pump_B.torque_pressure.enabled" magnitude="pump_B.torque_pressure.c_p" fit="pump_B.torque_pressure.c_p"/>
        <Effect name="pump_B.torque_pressure_abs" switch="pump_B.torque_pressure_abs.enabled" magnitude="pump_B.torque_pressure_abs.K_m" fit="pump_B.torque_pressure_abs.K_m"/>
        <Effect name="pump_B.torque_hydrodynamic" switch="pump_B.torque_hydrodynamic.enabled" magnitude="pump_B.torque_hydrodynamic.K_h" fit="pump_B.torque_hydrodynamic.K_h"/>
        <Effect name="pump_B.leak_table" switch="pump_B.leak_table.enabled" magnitude="pump_B.leak_table.K" fit="pump_B.leak_table.K pump_B.leak_table.s0 pump_B.leak_table.s1 pump_B.leak_table.s2 pump_B.leak_table.s3 pump_B.leak_table.s4 pump_B.leak_table.s5 pump_B.leak_table.s6 pump_B.leak_table.s7"/>
        <Effect name="pump_B.torque_loss_table" switch="pump_B.torque_loss_table.enabled" magnitude="pump_B.torque_loss_table.T_0" fit="pump_B.torque_loss_table.T_0 pump_B.torque_loss_table.s0 pump_B.torque_loss_table.s1 pump_B.torque_loss_table.s2 pump_B.torque_loss_table.s3 pump_B.torque_loss_table.s4 pump_B.torque_loss_table.s5 pump_B.torque_loss_table.s6 pump_B.torque_loss_table.s7 pump_B.torque_loss_table.r0 pump_B.torque_loss_table.r1 pump_B.torque_loss_table.r2 pump_B.torque_loss_table.r3 pump_B.torque_loss_table.r4 pump_B.torque_loss_table.r5 pump_B.torque_loss_table.r6 pump_B.torque_loss_table.r7"/>
        <Effect name="cylinder.leak_internal" switch="cylinder.leak_internal.enabled" magnitude="cylinder.leak_internal.K" fit="cylinder.leak_internal.K"/>
        <Effect name="cylinder.leak_rod_seal" switch="cylinder.leak_rod_seal.enabled" magnitude="cylinder.leak_rod_seal.K" fit="cylinder.leak_rod_seal.K"/>
        <Effect name="cylinder.friction_viscous" switch="cylinder.friction_viscous.enabled" magnitude="cylinder.friction_viscous.b" fit="cylinder.friction_viscous.b"/>
        <Effect name="cylinder.friction_coulomb" switch="cylinder.friction_coulomb.enabled" magnitude="cylinder.friction_coulomb.F_c" fit="cylinder.friction_coulomb.F_c"/>
        <Effect name="cylinder.friction_stribeck" switch="cylinder.friction_stribeck.enabled" magnitude="cylinder.friction_stribeck.F_s" fit="cylinder.friction_stribeck.F_s cylinder.friction_stribeck.v_s"/>
        <Effect name="cylinder.friction_pressure" switch="cylinder.friction_pressure.enabled" magnitude="cylinder.friction_pressure.k_pf" fit="cylinder.friction_pressure.k_pf"/>
        <Effect name="cylinder.friction_table" switch="cylinder.friction_table.enabled" magnitude="cylinder.friction_table.F_0" fit="cylinder.friction_table.F_0 cylinder.friction_table.s0 cylinder.friction_table.s1 cylinder.friction_table.s2 cylinder.friction_table.s3 cylinder.friction_table.s4 cylinder.friction_table.s5 cylinder.friction_table.s6 cylinder.friction_table.s7"/>
        <Effect name="cylinder.leak_table" switch="cylinder.leak_table.enabled" magnitude="cylinder.leak_table.K" fit="cylinder.leak_table.K cylinder.leak_table.s0 cylinder.leak_table.s1 cylinder.leak_table.s2 cylinder.leak_table.s3 cylinder.leak_table.s4 cylinder.leak_table.s5 cylinder.leak_table.s6 cylinder.leak_table.s7"/>
        <Effect name="cylinder.friction_lugre" switch="cylinder.friction_lugre.enabled" magnitude="cylinder.friction_lugre.F_c" fit="cylinder.friction_lugre.F_c cylinder.friction_lugre.r_s"/>
        <Effect name="acc_valve.leak_laminar" switch="acc_valve.leak_laminar.enabled" magnitude="acc_valve.leak_laminar.K" fit="acc_valve.leak_laminar.K"/>
        <Effect name="check_A.leak_laminar" switch="check_A.leak_laminar.enabled" magnitude="check_A.leak_laminar.K" fit="check_A.leak_laminar.K"/>
        <Effect name="check_B.leak_laminar" switch="check_B.leak_laminar.enabled" magnitude="check_B.leak_laminar.K" fit="check_B.leak_laminar.K"/>
        <Effect name="relief_A.leak_laminar" switch="relief_A.leak_laminar.enabled" magnitude="relief_A.leak_laminar.K" fit="relief_A.leak_laminar.K"/>
        <Effect name="relief_B.leak_laminar" switch="relief_B.leak_laminar.enabled" magnitude="relief_B.leak_laminar.K" fit="relief_B.leak_laminar.K"/>
        <Effect name="fluid.entrained_air" switch="fluid.entrained_air.enabled" magnitude="fluid.entrained_air.X0" fit="fluid.entrained_air.X0"/>
        <Effect name="fluid.heating" switch="fluid.heating.enabled" magnitude="fluid.heating.inv_C" fit="fluid.heating.inv_C"/>
        <PlantParameter name="gearbox.ratio"/>
        <PlantParameter name="pump_A.D"/>
        <PlantParameter name="pump_B.D"/>
        <PlantParameter name="cylinder.d_piston"/>
        <PlantParameter name="cylinder.d_rod"/>
        <PlantParameter name="cylinder.stroke"/>
        <PlantParameter name="cylinder.V_a0"/>
        <PlantParameter name="cylinder.V_b0"/>
        <PlantParameter name="cylinder.mass"/>
        <PlantParameter name="cylinder.x0"/>
        <PlantParameter name="cylinder.d_rod_a"/>
        <PlantParameter name="friction.sigma0"/>
        <PlantParameter name="friction.sigma1"/>
        <PlantParameter name="friction.sigma2"/>
        <PlantParameter name="friction.F_c"/>
        <PlantParameter name="friction.F_s"/>
        <PlantParameter name="friction.v_s"/>
        <PlantParameter name="boom.x_A"/>
        <PlantParameter name="boom.y_A"/>
        <PlantParameter name="boom.r_B"/>
        <PlantParameter name="boom.angle_B"/>
        <PlantParameter name="boom.L0"/>
        <PlantParameter name="boom.m_boom"/>
        <PlantParameter name="boom.r_boom"/>
        <PlantParameter name="boom.J_boom"/>
        <PlantParameter name="boom.m_load"/>
        <PlantParameter name="boom.r_load"/>
        <PlantParameter name="boom.angle_boom"/>
        <PlantParameter name="boom.m_2"/>
        <PlantParameter name="boom.r_2"/>
        <PlantParameter name="boom.angle_2"/>
        <PlantParameter name="boom.angle_load"/>
        <PlantParameter name="acc_valve.gain"/>
        <PlantParameter name="acc_valve.tau"/>
        <PlantParameter name="acc_valve.open0"/>
        <PlantParameter name="accumulator.V_gas"/>
        <PlantParameter name="accumulator.p_pre"/>
        <PlantParameter name="accumulator.n"/>
        <PlantParameter name="accumulator.margin"/>
        <PlantParameter name="check_A.p_crack"/>
        <PlantParameter name="check_A.gain"/>
        <PlantParameter name="check_B.p_crack"/>
        <PlantParameter name="check_B.gain"/>
        <PlantParameter name="relief_A.p_set"/>
        <PlantParameter name="relief_A.gain"/>
        <PlantParameter name="relief_B.p_set"/>
        <PlantParameter name="relief_B.gain"/>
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
    <ScalarVariable name="cylinder.load_force" valueReference="1" description="external load on the rod, + opposing extension" causality="input" variability="continuous">
      <Real unit="N" start="0.0" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="acc_valve.command" valueReference="2" description="opening command, 0 closed .. 1 open" causality="input" variability="continuous">
      <Real unit="1" start="1.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="A.p" valueReference="3" description="absolute pressure of node A" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="B.p" valueReference="4" description="absolute pressure of node B" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="acc.p" valueReference="5" description="absolute pressure of node acc" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="T.p" valueReference="6" description="absolute pressure of node T" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="A.beta" valueReference="7" description="effective bulk modulus of the oil at node A (with entrained air, if on)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="B.beta" valueReference="8" description="effective bulk modulus of the oil at node B (with entrained air, if on)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="acc.beta" valueReference="9" description="effective bulk modulus of the oil at node acc (with entrained air, if on)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="T.beta" valueReference="10" description="effective bulk modulus of the oil at node T (with entrained air, if on)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="drive.torque" valueReference="11" description="torque the drive delivers to hold the speed (drive)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="drive.P_shaft" valueReference="12" description="mechanical power delivered (drive)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="drive.P_loss" valueReference="13" description="power dissipated in drive" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.P_loss" valueReference="14" description="power dissipated in gearbox" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.q" valueReference="15" description="net flow from a to b (geometric flow minus leakage) (pump_A)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.q_leak" valueReference="16" description="total leakage from b back to a (pump_A)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque" valueReference="17" description="torque the unit takes from its shaft (negative when it drives the shaft) (pump_A)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.speed" valueReference="18" description="shaft speed (pump_A)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.P_hyd" valueReference="19" description="hydraulic power q (p_b - p_a) delivered (pump_A)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.P_shaft" valueReference="20" description="mechanical power torque * speed taken from the shaft (pump_A)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.P_leak" valueReference="21" description="power lost to leakage, q_leak (p_b - p_a) (pump_A)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.P_friction" valueReference="22" description="power lost to the friction torques, their sum times the speed (pump_A)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.dp" valueReference="23" description="pressure rise p_b - p_a across the unit (its load) (pump_A)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.P_loss" valueReference="24" description="power dissipated in pump_A" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.q" valueReference="25" description="net flow from a to b (geometric flow minus leakage) (pump_B)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.q_leak" valueReference="26" description="total leakage from b back to a (pump_B)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque" valueReference="27" description="torque the unit takes from its shaft (negative when it drives the shaft) (pump_B)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.speed" valueReference="28" description="shaft speed (pump_B)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.P_hyd" valueReference="29" description="hydraulic power q (p_b - p_a) delivered (pump_B)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.P_shaft" valueReference="30" description="mechanical power torque * speed taken from the shaft (pump_B)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.P_leak" valueReference="31" description="power lost to leakage, q_leak (p_b - p_a) (pump_B)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.P_friction" valueReference="32" description="power lost to the friction torques, their sum times the speed (pump_B)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.dp" valueReference="33" description="pressure rise p_b - p_a across the unit (its load) (pump_B)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.P_loss" valueReference="34" description="power dissipated in pump_B" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.x" valueReference="35" description="rod position from the retracted stop (cylinder)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.v" valueReference="36" description="rod velocity, + extending (cylinder)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.F_pressure" valueReference="37" description="pressure force on the piston, + extending (cylinder)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.F_friction" valueReference="38" description="friction force of the enabled terms, + opposing extension (cylinder)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.F_end" valueReference="39" description="end-stop force, + extending (cylinder)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.P_cylinder" valueReference="40" description="power of the chamber pressures on the piston, F_pressure v (cylinder)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.P_loss" valueReference="41" description="power dissipated in cylinder" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="friction.F" valueReference="42" description="friction force, + opposing extension (friction)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="friction.P_loss" valueReference="43" description="power dissipated in friction" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="boom.theta" valueReference="44" description="boom angle from the horizontal (boom)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="boom.F_gravity" valueReference="45" description="rod force that holds the boom against gravity (boom)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="boom.P_loss" valueReference="46" description="power dissipated in boom" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="acc_valve.q" valueReference="47" description="flow from a to b (acc_valve)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="acc_valve.opening" valueReference="48" description="opening, 0 .. 1 (acc_valve)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="acc_valve.P_loss" valueReference="49" description="power dissipated in acc_valve" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="accumulator.V_oil" valueReference="50" description="oil volume inside (accumulator)" causality="output" variability="continuous">
      <Real unit="m3"/>
    </ScalarVariable>
    <ScalarVariable name="accumulator.p" valueReference="51" description="oil (and gas) pressure (accumulator)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="accumulator.P_loss" valueReference="52" description="power dissipated in accumulator" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="check_A.q" valueReference="53" description="flow from a to b (check_A)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="check_A.P_loss" valueReference="54" description="power dissipated in check_A" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="check_B.q" valueReference="55" description="flow from a to b (check_B)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="check_B.P_loss" valueReference="56" description="power dissipated in check_B" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.q" valueReference="57" description="flow from a to b (relief_A)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.P_loss" valueReference="58" description="power dissipated in relief_A" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.q" valueReference="59" description="flow from a to b (relief_B)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.P_loss" valueReference="60" description="power dissipated in relief_B" causality="output" variability="continuous">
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
    <ScalarVariable name="gearbox.ratio" valueReference="73" description="speed ratio w_out / w_in" causality="parameter" variability="fixed">
      <Real unit="1" start="0.6666666666666666" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.D" valueReference="74" description="geometric displacement per revolution" causality="parameter" variability="fixed">
      <Real unit="m3/rev" start="2.28e-5" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_regression.enabled" valueReference="75" description="switches on the effect of pump_A: the thesis&apos;s regression alpha0 + beta1 |dp| + beta2 sqrt|dp| + beta3 ln T, clipped at 0, from the high port to the low one" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_regression.alpha0" valueReference="76" description="intercept" causality="parameter" variability="tunable">
      <Real unit="m3/s" start="-0.0003615" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_regression.beta1" valueReference="77" description="coefficient of |dp|" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="-2.655e-13" min="-1e-6" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_regression.beta2" valueReference="78" description="coefficient of sqrt(|dp|)" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa0.5)" start="4.437e-9" min="-0.001" max="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_regression.beta3" valueReference="79" description="coefficient of ln(T / 1 K)" causality="parameter" variability="tunable">
      <Real unit="m3/s" start="6.302e-5" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_regression.dp_s" valueReference="80" description="pressure over which the leakage changes direction" causality="parameter" variability="tunable">
      <Real unit="Pa" start="10000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_regression.q" valueReference="81" description="the thesis&apos;s regression alpha0 + beta1 |dp| + beta2 sqrt|dp| + beta3 ln T, clipped at 0, from the high port to the low one (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_laminar.enabled" valueReference="82" description="switches on the effect of pump_A: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_laminar.K" valueReference="83" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_laminar.q" valueReference="84" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_laminar.q_visc" valueReference="85" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_laminar_mu.enabled" valueReference="86" description="switches on the effect of pump_A: laminar leakage K_mu dp / mu, growing as the oil thins with temperature" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_laminar_mu.K_mu" valueReference="87" description="leakage coefficient times the dynamic viscosity" causality="parameter" variability="tunable">
      <Real unit="m3" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_laminar_mu.q" valueReference="88" description="laminar leakage K_mu dp / mu, growing as the oil thins with temperature (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_turbulent.enabled" valueReference="89" description="switches on the effect of pump_A: turbulent (square-root) leakage K_t dp / sqrt(|dp| + dp_s) across the unit" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_turbulent.K_t" valueReference="90" description="turbulent leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa0.5)" start="0.0" min="0.0" max="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_turbulent.dp_s" valueReference="91" description="pressure below which the square root becomes linear" causality="parameter" variability="tunable">
      <Real unit="Pa" start="10000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_turbulent.q" valueReference="92" description="turbulent (square-root) leakage K_t dp / sqrt(|dp| + dp_s) across the unit (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_speed.enabled" valueReference="93" description="switches on the effect of pump_A: speed-dependent leakage C |w| dp across the unit" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_speed.C" valueReference="94" description="leakage coefficient per unit of shaft speed" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa.rad/s)" start="0.0" min="0.0" max="1e-9"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_speed.q" valueReference="95" description="speed-dependent leakage C |w| dp across the unit (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_motoring.enabled" valueReference="96" description="switches on the effect of pump_A: two-quadrant pumping: where the pressure would drive the unit as a motor (w dp &lt; 0) it bypasses K_m dp, opening over the motoring speed w_c" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_motoring.K_m" valueReference="97" description="bypass coefficient of the unit driven as a motor" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_motoring.w_c" valueReference="98" description="motoring speed over which the bypass opens" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="2.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_motoring.q" valueReference="99" description="two-quadrant pumping: where the pressure would drive the unit as a motor (w dp &lt; 0) it bypasses K_m dp, opening over the motoring speed w_c (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_viscous.enabled" valueReference="100" description="switches on the effect of pump_A: viscous friction torque B w" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_viscous.B" valueReference="101" description="viscous friction coefficient" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_viscous.T" valueReference="102" description="viscous friction torque B w (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_viscous.T_visc" valueReference="103" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_viscous_mu.enabled" valueReference="104" description="switches on the effect of pump_A: viscous friction torque K_v mu w, proportional to the oil&apos;s dynamic viscosity" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_viscous_mu.K_v" valueReference="105" description="viscous loss per viscosity (torque / (mu w))" causality="parameter" variability="tunable">
      <Real unit="m3" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_viscous_mu.T" valueReference="106" description="viscous friction torque K_v mu w, proportional to the oil&apos;s dynamic viscosity (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_coulomb.enabled" valueReference="107" description="switches on the effect of pump_A: Coulomb friction torque T_c tanh(w / w_c)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_coulomb.T_c" valueReference="108" description="Coulomb friction torque" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_coulomb.w_c" valueReference="109" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_coulomb.T" valueReference="110" description="Coulomb friction torque T_c tanh(w / w_c) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_stribeck.enabled" valueReference="111" description="switches on the effect of pump_A: Stribeck breakaway torque T_s exp(-(w/w_s)^2) tanh(w / w_c) on top of Coulomb" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_stribeck.T_s" valueReference="112" description="breakaway torque above Coulomb" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_stribeck.w_s" valueReference="113" description="Stribeck speed" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="5.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_stribeck.w_c" valueReference="114" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="0.5" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_stribeck.T" valueReference="115" description="Stribeck breakaway torque T_s exp(-(w/w_s)^2) tanh(w / w_c) on top of Coulomb (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_pressure.enabled" valueReference="116" description="switches on the effect of pump_A: friction torque proportional to the pressure load, c_p D |dp| tanh(w / w_c): a fraction of the unit&apos;s ideal torque" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_pressure.c_p" valueReference="117" description="friction torque as a fraction of the ideal torque D |dp|" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_pressure.w_c" valueReference="118" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_pressure.T" valueReference="119" description="friction torque proportional to the pressure load, c_p D |dp| tanh(w / w_c): a fraction of the unit&apos;s ideal torque (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_pressure_abs.enabled" valueReference="120" description="switches on the effect of pump_A: friction torque proportional to the pressure difference, K_m |dp| tanh(w / w_c) (K_m = c_p D)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_pressure_abs.K_m" valueReference="121" description="torque per pressure difference" causality="parameter" variability="tunable">
      <Real unit="m3/rad" start="0.0" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_pressure_abs.w_c" valueReference="122" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_pressure_abs.T" valueReference="123" description="friction torque proportional to the pressure difference, K_m |dp| tanh(w / w_c) (K_m = c_p D) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_hydrodynamic.enabled" valueReference="124" description="switches on the effect of pump_A: hydrodynamic (churning) torque K_h w |w|" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_hydrodynamic.K_h" valueReference="125" description="torque per speed squared" causality="parameter" variability="tunable">
      <Real unit="N.m.s2/rad2" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_hydrodynamic.T" valueReference="126" description="hydrodynamic (churning) torque K_h w |w| (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_table.enabled" valueReference="127" description="switches on the effect of pump_A: leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_table.K" valueReference="128" description="leakage coefficient the slopes are relative to" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_table.s0" valueReference="129" description="slope relative to the magnitude, from this knot on at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_table.s1" valueReference="130" description="slope relative to the magnitude, from this knot on at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_table.s2" valueReference="131" description="slope relative to the magnitude, from this knot on at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_table.s3" valueReference="132" description="slope relative to the magnitude, from this knot on at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_table.s4" valueReference="133" description="slope relative to the magnitude, from this knot on at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_table.s5" valueReference="134" description="slope relative to the magnitude, from this knot on at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_table.s6" valueReference="135" description="slope relative to the magnitude, from this knot on at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_table.s7" valueReference="136" description="slope relative to the magnitude, from this knot on at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_table.dp_span" valueReference="137" description="pressure difference of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="Pa" start="20000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_table.q" valueReference="138" description="leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2 (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_loss_table.enabled" valueReference="139" description="switches on the effect of pump_A: friction torque over the shaft&apos;s speed and the unit&apos;s pressure load, T_0 tanh(w / w_c) [L(|w|) + |dp| / dp_span M(|w|)], L through s0..s7 and M through r0..r7 at the knots w_span (k/7)^2 (no load away from a pump or motor)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_loss_table.T_0" valueReference="140" description="torque scale of the curve" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_loss_table.s0" valueReference="141" description="level relative to the magnitude at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_loss_table.s1" valueReference="142" description="level relative to the magnitude at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_loss_table.s2" valueReference="143" description="level relative to the magnitude at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_loss_table.s3" valueReference="144" description="level relative to the magnitude at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_loss_table.s4" valueReference="145" description="level relative to the magnitude at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_loss_table.s5" valueReference="146" description="level relative to the magnitude at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_loss_table.s6" valueReference="147" description="level relative to the magnitude at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_loss_table.s7" valueReference="148" description="level relative to the magnitude at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_loss_table.r0" valueReference="149" description="excess at the load dp_span relative to the magnitude, at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_loss_table.r1" valueReference="150" description="excess at the load dp_span relative to the magnitude, at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_loss_table.r2" valueReference="151" description="excess at the load dp_span relative to the magnitude, at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_loss_table.r3" valueReference="152" description="excess at the load dp_span relative to the magnitude, at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_loss_table.r4" valueReference="153" description="excess at the load dp_span relative to the magnitude, at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_loss_table.r5" valueReference="154" description="excess at the load dp_span relative to the magnitude, at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_loss_table.r6" valueReference="155" description="excess at the load dp_span relative to the magnitude, at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_loss_table.r7" valueReference="156" description="excess at the load dp_span relative to the magnitude, at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_loss_table.w_span" valueReference="157" description="speed of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="300.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_loss_table.dp_span" valueReference="158" description="pressure load at which the load curve M holds: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="Pa" start="20000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_loss_table.w_c" valueReference="159" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_loss_table.T" valueReference="160" description="friction torque over the shaft&apos;s speed and the unit&apos;s pressure load, T_0 tanh(w / w_c) [L(|w|) + |dp| / dp_span M(|w|)], L through s0..s7 and M through r0..r7 at the knots w_span (k/7)^2 (no load away from a pump or motor) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.D" valueReference="161" description="geometric displacement per revolution" causality="parameter" variability="fixed">
      <Real unit="m3/rev" start="1.44e-5" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_regression.enabled" valueReference="162" description="switches on the effect of pump_B: the thesis&apos;s regression alpha0 + beta1 |dp| + beta2 sqrt|dp| + beta3 ln T, clipped at 0, from the high port to the low one" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_regression.alpha0" valueReference="163" description="intercept" causality="parameter" variability="tunable">
      <Real unit="m3/s" start="-0.0004744843" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_regression.beta1" valueReference="164" description="coefficient of |dp|" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="-3.484801e-13" min="-1e-6" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_regression.beta2" valueReference="165" description="coefficient of sqrt(|dp|)" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa0.5)" start="5.823753e-9" min="-0.001" max="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_regression.beta3" valueReference="166" description="coefficient of ln(T / 1 K)" causality="parameter" variability="tunable">
      <Real unit="m3/s" start="8.271646e-5" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_regression.dp_s" valueReference="167" description="pressure over which the leakage changes direction" causality="parameter" variability="tunable">
      <Real unit="Pa" start="10000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_regression.q" valueReference="168" description="the thesis&apos;s regression alpha0 + beta1 |dp| + beta2 sqrt|dp| + beta3 ln T, clipped at 0, from the high port to the low one (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_laminar.enabled" valueReference="169" description="switches on the effect of pump_B: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_laminar.K" valueReference="170" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_laminar.q" valueReference="171" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_laminar.q_visc" valueReference="172" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_laminar_mu.enabled" valueReference="173" description="switches on the effect of pump_B: laminar leakage K_mu dp / mu, growing as the oil thins with temperature" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_laminar_mu.K_mu" valueReference="174" description="leakage coefficient times the dynamic viscosity" causality="parameter" variability="tunable">
      <Real unit="m3" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_laminar_mu.q" valueReference="175" description="laminar leakage K_mu dp / mu, growing as the oil thins with temperature (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_turbulent.enabled" valueReference="176" description="switches on the effect of pump_B: turbulent (square-root) leakage K_t dp / sqrt(|dp| + dp_s) across the unit" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_turbulent.K_t" valueReference="177" description="turbulent leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa0.5)" start="0.0" min="0.0" max="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_turbulent.dp_s" valueReference="178" description="pressure below which the square root becomes linear" causality="parameter" variability="tunable">
      <Real unit="Pa" start="10000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_turbulent.q" valueReference="179" description="turbulent (square-root) leakage K_t dp / sqrt(|dp| + dp_s) across the unit (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_speed.enabled" valueReference="180" description="switches on the effect of pump_B: speed-dependent leakage C |w| dp across the unit" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_speed.C" valueReference="181" description="leakage coefficient per unit of shaft speed" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa.rad/s)" start="0.0" min="0.0" max="1e-9"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_speed.q" valueReference="182" description="speed-dependent leakage C |w| dp across the unit (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_motoring.enabled" valueReference="183" description="switches on the effect of pump_B: two-quadrant pumping: where the pressure would drive the unit as a motor (w dp &lt; 0) it bypasses K_m dp, opening over the motoring speed w_c" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_motoring.K_m" valueReference="184" description="bypass coefficient of the unit driven as a motor" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_motoring.w_c" valueReference="185" description="motoring speed over which the bypass opens" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="2.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_motoring.q" valueReference="186" description="two-quadrant pumping: where the pressure would drive the unit as a motor (w dp &lt; 0) it bypasses K_m dp, opening over the motoring speed w_c (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_viscous.enabled" valueReference="187" description="switches on the effect of pump_B: viscous friction torque B w" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_viscous.B" valueReference="188" description="viscous friction coefficient" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_viscous.T" valueReference="189" description="viscous friction torque B w (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_viscous.T_visc" valueReference="190" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_viscous_mu.enabled" valueReference="191" description="switches on the effect of pump_B: viscous friction torque K_v mu w, proportional to the oil&apos;s dynamic viscosity" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_viscous_mu.K_v" valueReference="192" description="viscous loss per viscosity (torque / (mu w))" causality="parameter" variability="tunable">
      <Real unit="m3" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_viscous_mu.T" valueReference="193" description="viscous friction torque K_v mu w, proportional to the oil&apos;s dynamic viscosity (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_coulomb.enabled" valueReference="194" description="switches on the effect of pump_B: Coulomb friction torque T_c tanh(w / w_c)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_coulomb.T_c" valueReference="195" description="Coulomb friction torque" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_coulomb.w_c" valueReference="196" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_coulomb.T" valueReference="197" description="Coulomb friction torque T_c tanh(w / w_c) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_stribeck.enabled" valueReference="198" description="switches on the effect of pump_B: Stribeck breakaway torque T_s exp(-(w/w_s)^2) tanh(w / w_c) on top of Coulomb" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_stribeck.T_s" valueReference="199" description="breakaway torque above Coulomb" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_stribeck.w_s" valueReference="200" description="Stribeck speed" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="5.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_stribeck.w_c" valueReference="201" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="0.5" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_stribeck.T" valueReference="202" description="Stribeck breakaway torque T_s exp(-(w/w_s)^2) tanh(w / w_c) on top of Coulomb (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_pressure.enabled" valueReference="203" description="switches on the effect of pump_B: friction torque proportional to the pressure load, c_p D |dp| tanh(w / w_c): a fraction of the unit&apos;s ideal torque" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_pressure.c_p" valueReference="204" description="friction torque as a fraction of the ideal torque D |dp|" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_pressure.w_c" valueReference="205" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_pressure.T" valueReference="206" description="friction torque proportional to the pressure load, c_p D |dp| tanh(w / w_c): a fraction of the unit&apos;s ideal torque (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_pressure_abs.enabled" valueReference="207" description="switches on the effect of pump_B: friction torque proportional to the pressure difference, K_m |dp| tanh(w / w_c) (K_m = c_p D)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_pressure_abs.K_m" valueReference="208" description="torque per pressure difference" causality="parameter" variability="tunable">
      <Real unit="m3/rad" start="0.0" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_pressure_abs.w_c" valueReference="209" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_pressure_abs.T" valueReference="210" description="friction torque proportional to the pressure difference, K_m |dp| tanh(w / w_c) (K_m = c_p D) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_hydrodynamic.enabled" valueReference="211" description="switches on the effect of pump_B: hydrodynamic (churning) torque K_h w |w|" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_hydrodynamic.K_h" valueReference="212" description="torque per speed squared" causality="parameter" variability="tunable">
      <Real unit="N.m.s2/rad2" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_hydrodynamic.T" valueReference="213" description="hydrodynamic (churning) torque K_h w |w| (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_table.enabled" valueReference="214" description="switches on the effect of pump_B: leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_table.K" valueReference="215" description="leakage coefficient the slopes are relative to" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_table.s0" valueReference="216" description="slope relative to the magnitude, from this knot on at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_table.s1" valueReference="217" description="slope relative to the magnitude, from this knot on at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_table.s2" valueReference="218" description="slope relative to the magnitude, from this knot on at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_table.s3" valueReference="219" description="slope relative to the magnitude, from this knot on at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_table.s4" valueReference="220" description="slope relative to the magnitude, from this knot on at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_table.s5" valueReference="221" description="slope relative to the magnitude, from this knot on at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_table.s6" valueReference="222" description="slope relative to the magnitude, from this knot on at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_table.s7" valueReference="223" description="slope relative to the magnitude, from this knot on at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_table.dp_span" valueReference="224" description="pressure difference of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="Pa" start="20000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_table.q" valueReference="225" description="leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2 (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_loss_table.enabled" valueReference="226" description="switches on the effect of pump_B: friction torque over the shaft&apos;s speed and the unit&apos;s pressure load, T_0 tanh(w / w_c) [L(|w|) + |dp| / dp_span M(|w|)], L through s0..s7 and M through r0..r7 at the knots w_span (k/7)^2 (no load away from a pump or motor)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_loss_table.T_0" valueReference="227" description="torque scale of the curve" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_loss_table.s0" valueReference="228" description="level relative to the magnitude at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_loss_table.s1" valueReference="229" description="level relative to the magnitude at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_loss_table.s2" valueReference="230" description="level relative to the magnitude at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_loss_table.s3" valueReference="231" description="level relative to the magnitude at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_loss_table.s4" valueReference="232" description="level relative to the magnitude at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_loss_table.s5" valueReference="233" description="level relative to the magnitude at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_loss_table.s6" valueReference="234" description="level relative to the magnitude at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_loss_table.s7" valueReference="235" description="level relative to the magnitude at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_loss_table.r0" valueReference="236" description="excess at the load dp_span relative to the magnitude, at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_loss_table.r1" valueReference="237" description="excess at the load dp_span relative to the magnitude, at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_loss_table.r2" valueReference="238" description="excess at the load dp_span relative to the magnitude, at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_loss_table.r3" valueReference="239" description="excess at the load dp_span relative to the magnitude, at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_loss_table.r4" valueReference="240" description="excess at the load dp_span relative to the magnitude, at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_loss_table.r5" valueReference="241" description="excess at the load dp_span relative to the magnitude, at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_loss_table.r6" valueReference="242" description="excess at the load dp_span relative to the magnitude, at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_loss_table.r7" valueReference="243" description="excess at the load dp_span relative to the magnitude, at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_loss_table.w_span" valueReference="244" description="speed of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="300.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_loss_table.dp_span" valueReference="245" description="pressure load at which the load curve M holds: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="Pa" start="20000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_loss_table.w_c" valueReference="246" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque_loss_table.T" valueReference="247" description="friction torque over the shaft&apos;s speed and the unit&apos;s pressure load, T_0 tanh(w / w_c) [L(|w|) + |dp| / dp_span M(|w|)], L through s0..s7 and M through r0..r7 at the knots w_span (k/7)^2 (no load away from a pump or motor) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.d_piston" valueReference="248" description="piston diameter" causality="parameter" variability="fixed">
      <Real unit="m" start="0.06" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.d_rod" valueReference="249" description="rod diameter" causality="parameter" variability="fixed">
      <Real unit="m" start="0.03" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.stroke" valueReference="250" description="stroke" causality="parameter" variability="fixed">
      <Real unit="m" start="0.4" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.V_a0" valueReference="251" description="dead volume of chamber A at x = 0 (with its hose)" causality="parameter" variability="fixed">
      <Real unit="m3" start="5.58e-5" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.V_b0" valueReference="252" description="dead volume of chamber B at x = stroke (with its hose)" causality="parameter" variability="fixed">
      <Real unit="m3" start="1.82e-5" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.mass" valueReference="253" description="moving mass of piston, rod and the load carried by it" causality="parameter" variability="fixed">
      <Real unit="kg" start="10.0" min="0.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.x0" valueReference="254" description="initial rod position" causality="parameter" variability="fixed">
      <Real unit="m" start="0.1" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.k_stop" valueReference="255" description="end-stop stiffness (0: no stops, or an end_stops part)" causality="parameter" variability="fixed">
      <Real unit="N/m" start="170000000.0" min="0.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.d_stop" valueReference="256" description="end-stop damping" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="19900.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.d_rod_a" valueReference="257" description="diameter of a second rod through chamber A (0: single-rod cylinder)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_internal.enabled" valueReference="258" description="switches on the effect of cylinder: laminar leakage K (p_a - p_b) across the piston" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_internal.K" valueReference="259" description="laminar leakage coefficient across the piston" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_internal.q" valueReference="260" description="laminar leakage K (p_a - p_b) across the piston (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_internal.q_visc" valueReference="261" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_rod_seal.enabled" valueReference="262" description="switches on the effect of cylinder: laminar leakage K (p_b - p_atm) past the rod seal, lost to the outside" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_rod_seal.K" valueReference="263" description="laminar leakage coefficient of the rod seal" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_rod_seal.q" valueReference="264" description="laminar leakage K (p_b - p_atm) past the rod seal, lost to the outside (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_rod_seal.q_visc" valueReference="265" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_viscous.enabled" valueReference="266" description="switches on the effect of cylinder: viscous friction force b v" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_viscous.b" valueReference="267" description="viscous friction coefficient" causality="parameter" variability="tunable">
      <Real unit="N.s/m" start="0.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_viscous.F" valueReference="268" description="viscous friction force b v (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_viscous.F_visc" valueReference="269" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_coulomb.enabled" valueReference="270" description="switches on the effect of cylinder: Coulomb friction force F_c tanh(v / v_c)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_coulomb.F_c" valueReference="271" description="Coulomb friction force" causality="parameter" variability="tunable">
      <Real unit="N" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_coulomb.v_c" valueReference="272" description="velocity that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="m/s" start="0.001" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_coulomb.F" valueReference="273" description="Coulomb friction force F_c tanh(v / v_c) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_stribeck.enabled" valueReference="274" description="switches on the effect of cylinder: Stribeck breakaway force F_s exp(-(v/v_s)^2) tanh(v / v_c) on top of Coulomb" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_stribeck.F_s" valueReference="275" description="breakaway force above Coulomb" causality="parameter" variability="tunable">
      <Real unit="N" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_stribeck.v_s" valueReference="276" description="Stribeck velocity, over which the excess decays" causality="parameter" variability="tunable">
      <Real unit="m/s" start="0.005" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_stribeck.v_c" valueReference="277" description="velocity that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="m/s" start="0.001" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_stribeck.F" valueReference="278" description="Stribeck breakaway force F_s exp(-(v/v_s)^2) tanh(v / v_c) on top of Coulomb (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_pressure.enabled" valueReference="279" description="switches on the effect of cylinder: seal friction growing with the chamber pressures, k_pf ((p_a - p_atm) + (p_b - p_atm)) tanh(v / v_c)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_pressure.k_pf" valueReference="280" description="friction force per pascal of gauge chamber pressure" causality="parameter" variability="tunable">
      <Real unit="N/Pa" start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_pressure.v_c" valueReference="281" description="velocity that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="m/s" start="0.001" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_pressure.F" valueReference="282" description="seal friction growing with the chamber pressures, k_pf ((p_a - p_atm) + (p_b - p_atm)) tanh(v / v_c) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.enabled" valueReference="283" description="switches on the effect of cylinder: friction force over the rod&apos;s speed, F_0 tanh(v / v_c) L(|v|), L piecewise linear through s0..s7 at the knots v_span (k/7)^2" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.F_0" valueReference="284" description="force scale of the curve" causality="parameter" variability="tunable">
      <Real unit="N" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.s0" valueReference="285" description="level relative to the magnitude at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.s1" valueReference="286" description="level relative to the magnitude at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.s2" valueReference="287" description="level relative to the magnitude at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.s3" valueReference="288" description="level relative to the magnitude at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.s4" valueReference="289" description="level relative to the magnitude at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.s5" valueReference="290" description="level relative to the magnitude at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.s6" valueReference="291" description="level relative to the magnitude at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.s7" valueReference="292" description="level relative to the magnitude at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.v_span" valueReference="293" description="speed of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="m/s" start="0.1" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.v_c" valueReference="294" description="velocity that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="m/s" start="0.001" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.F" valueReference="295" description="friction force over the rod&apos;s speed, F_0 tanh(v / v_c) L(|v|), L piecewise linear through s0..s7 at the knots v_span (k/7)^2 (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_table.enabled" valueReference="296" description="switches on the effect of cylinder: leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_table.K" valueReference="297" description="leakage coefficient the slopes are relative to" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_table.s0" valueReference="298" description="slope relative to the magnitude, from this knot on at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_table.s1" valueReference="299" description="slope relative to the magnitude, from this knot on at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_table.s2" valueReference="300" description="slope relative to the magnitude, from this knot on at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_table.s3" valueReference="301" description="slope relative to the magnitude, from this knot on at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_table.s4" valueReference="302" description="slope relative to the magnitude, from this knot on at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_table.s5" valueReference="303" description="slope relative to the magnitude, from this knot on at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_table.s6" valueReference="304" description="slope relative to the magnitude, from this knot on at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_table.s7" valueReference="305" description="slope relative to the magnitude, from this knot on at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_table.dp_span" valueReference="306" description="pressure difference of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="Pa" start="20000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_table.q" valueReference="307" description="leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2 (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_lugre.enabled" valueReference="308" description="switches on the effect of cylinder: LuGre friction force sigma0 z + sigma1 dz/dt, dz/dt = v - sigma0 |v| z / g(v), g = F_c (1 + (r_s - 1) exp(-(v/v_s)^2)): presliding, Stribeck curve, frictional lag" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_lugre.F_c" valueReference="309" description="Coulomb force" causality="parameter" variability="tunable">
      <Real unit="N" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_lugre.r_s" valueReference="310" description="static (breakaway) over Coulomb force, F_s / F_c" causality="parameter" variability="tunable">
      <Real unit="1" start="1.5" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_lugre.v_s" valueReference="311" description="Stribeck velocity" causality="parameter" variability="tunable">
      <Real unit="m/s" start="0.001" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_lugre.sigma0" valueReference="312" description="bristle stiffness" causality="parameter" variability="tunable">
      <Real unit="N/m" start="30000000.0" min="0.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_lugre.sigma1" valueReference="313" description="bristle damping" causality="parameter" variability="tunable">
      <Real unit="N.s/m" start="5480.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_lugre.F" valueReference="314" description="LuGre friction force sigma0 z + sigma1 dz/dt, dz/dt = v - sigma0 |v| z / g(v), g = F_c (1 + (r_s - 1) exp(-(v/v_s)^2)): presliding, Stribeck curve, frictional lag (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="friction.sigma0" valueReference="315" description="bristle stiffness" causality="parameter" variability="fixed">
      <Real unit="N/m" start="300000.0" min="0.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.sigma1" valueReference="316" description="bristle damping" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="547.72" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.sigma2" valueReference="317" description="viscous friction" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="41195.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.F_c" valueReference="318" description="Coulomb force" causality="parameter" variability="fixed">
      <Real unit="N" start="87.61" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.F_s" valueReference="319" description="static (breakaway) force" causality="parameter" variability="fixed">
      <Real unit="N" start="300.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.v_s" valueReference="320" description="Stribeck velocity" causality="parameter" variability="fixed">
      <Real unit="m/s" start="0.0005" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.x_A" valueReference="321" description="base pivot A, horizontal from the boom pivot O" causality="parameter" variability="fixed">
      <Real unit="m" start="0.17069616" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.y_A" valueReference="322" description="base pivot A, vertical from O" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.96806602" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.r_B" valueReference="323" description="distance from O to the rod&apos;s pivot B on the boom" causality="parameter" variability="fixed">
      <Real unit="m" start="0.637" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.angle_B" valueReference="324" description="angle of OB from the boom axis" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.L0" valueReference="325" description="pin-to-pin cylinder length at x = 0" causality="parameter" variability="fixed">
      <Real unit="m" start="1.07451901" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.m_boom" valueReference="326" description="boom mass (its first link)" causality="parameter" variability="fixed">
      <Real unit="kg" start="17.06" min="0.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.r_boom" valueReference="327" description="distance of the boom&apos;s centre of gravity from O" causality="parameter" variability="fixed">
      <Real unit="m" start="0.394" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.J_boom" valueReference="328" description="the links&apos; inertia about their own centres of gravity" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="2.92602" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.m_load" valueReference="329" description="payload at the tip" causality="parameter" variability="fixed">
      <Real unit="kg" start="58.32" min="0.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.r_load" valueReference="330" description="distance of the payload from O" causality="parameter" variability="fixed">
      <Real unit="m" start="1.72" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.angle_boom" valueReference="331" description="angle of the boom&apos;s centre of gravity from the boom axis" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.m_2" valueReference="332" description="a second link&apos;s mass" causality="parameter" variability="fixed">
      <Real unit="kg" start="29.65" min="0.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.r_2" valueReference="333" description="distance of the second link&apos;s centre of gravity from O" causality="parameter" variability="fixed">
      <Real unit="m" start="1.11" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.angle_2" valueReference="334" description="angle of the second link&apos;s centre of gravity from the boom axis" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.angle_load" valueReference="335" description="angle of the payload from the boom axis" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="acc_valve.gain" valueReference="336" description="conductance when fully open" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="1e-9" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="acc_valve.tau" valueReference="337" description="time constant of the opening" causality="parameter" variability="fixed">
      <Real unit="s" start="0.05" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="acc_valve.open0" valueReference="338" description="initial opening" causality="parameter" variability="fixed">
      <Real unit="1" start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="acc_valve.leak_laminar.enabled" valueReference="339" description="switches on the effect of acc_valve: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="acc_valve.leak_laminar.K" valueReference="340" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="acc_valve.leak_laminar.q" valueReference="341" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="acc_valve.leak_laminar.q_visc" valueReference="342" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="accumulator.V_gas" valueReference="343" description="gas volume at precharge (the accumulator&apos;s size)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.0007" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="accumulator.p_pre" valueReference="344" description="absolute precharge pressure" causality="parameter" variability="fixed">
      <Real unit="Pa" start="1100000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="accumulator.n" valueReference="345" description="polytropic exponent of the gas" causality="parameter" variability="fixed">
      <Real unit="1" start="1.4" min="1.0" max="1.67"/>
    </ScalarVariable>
    <ScalarVariable name="accumulator.margin" valueReference="346" description="fraction of the gas volume left when full" causality="parameter" variability="fixed">
      <Real unit="1" start="0.1" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="check_A.p_crack" valueReference="347" description="cracking pressure difference" causality="parameter" variability="fixed">
      <Real unit="Pa" start="30000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="check_A.gain" valueReference="348" description="flow gain above cracking" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="check_A.leak_laminar.enabled" valueReference="349" description="switches on the effect of check_A: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="check_A.leak_laminar.K" valueReference="350" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="check_A.leak_laminar.q" valueReference="351" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="check_A.leak_laminar.q_visc" valueReference="352" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="check_B.p_crack" valueReference="353" description="cracking pressure difference" causality="parameter" variability="fixed">
      <Real unit="Pa" start="30000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="check_B.gain" valueReference="354" description="flow gain above cracking" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="check_B.leak_laminar.enabled" valueReference="355" description="switches on the effect of check_B: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="check_B.leak_laminar.K" valueReference="356" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="check_B.leak_laminar.q" valueReference="357" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="check_B.leak_laminar.q_visc" valueReference="358" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.p_set" valueReference="359" description="setting (pressure difference)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="15000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.gain" valueReference="360" description="flow gain above the setting" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.leak_laminar.enabled" valueReference="361" description="switches on the effect of relief_A: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.leak_laminar.K" valueReference="362" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.leak_laminar.q" valueReference="363" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.leak_laminar.q_visc" valueReference="364" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.p_set" valueReference="365" description="setting (pressure difference)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="15000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.gain" valueReference="366" description="flow gain above the setting" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.leak_laminar.enabled" valueReference="367" description="switches on the effect of relief_B: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.leak_laminar.K" valueReference="368" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.leak_laminar.q" valueReference="369" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.leak_laminar.q_visc" valueReference="370" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="tank.p" valueReference="371" description="absolute pressure of the reservoir" causality="parameter" variability="fixed">
      <Real unit="Pa" start="100000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="A.p0" valueReference="372" description="initial absolute pressure of node A" causality="parameter" variability="fixed">
      <Real unit="Pa" start="1745663.2" min="1000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="B.p0" valueReference="373" description="initial absolute pressure of node B" causality="parameter" variability="fixed">
      <Real unit="Pa" start="1100000.0" min="1000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="acc.p0" valueReference="374" description="initial absolute pressure of node acc" causality="parameter" variability="fixed">
      <Real unit="Pa" start="1100000.0" min="1000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.beta_oil" valueReference="375" description="bulk modulus of the oil without air" causality="parameter" variability="tunable">
      <Real unit="Pa" start="1400000000.0" min="10000000.0" max="10000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.density" valueReference="376" description="oil density at the reference temperature" causality="parameter" variability="tunable">
      <Real unit="kg/m3" start="870.0" min="500.0" max="2000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.expansion" valueReference="377" description="volumetric thermal expansion of the oil" causality="parameter" variability="tunable">
      <Real unit="1/K" start="0.0007" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.temperature" valueReference="378" description="reference temperature: the oil&apos;s, unless it heats, and the one at which the viscosity-dependent coefficients hold" causality="parameter" variability="tunable">
      <Real unit="K" start="293.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.nu_1" valueReference="379" description="kinematic viscosity at T_1 (ASTM D341 through two points)" causality="parameter" variability="tunable">
      <Real unit="m2/s" start="4.6e-5" min="1e-6" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.T_1" valueReference="380" description="temperature of nu_1" causality="parameter" variability="tunable">
      <Real unit="K" start="313.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.nu_2" valueReference="381" description="kinematic viscosity at T_2" causality="parameter" variability="tunable">
      <Real unit="m2/s" start="6.8e-6" min="1e-6" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.T_2" valueReference="382" description="temperature of nu_2" causality="parameter" variability="tunable">
      <Real unit="K" start="373.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.entrained_air.enabled" valueReference="383" description="switches on the effect of the oil: entrained air in the oil (Nykanen bulk modulus, floored at 1e-3 beta_oil)" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.entrained_air.X0" valueReference="384" description="volume fraction of free air at p_ref" causality="parameter" variability="tunable">
      <Real unit="1" start="0.045" min="0.0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.entrained_air.n_air" valueReference="385" description="polytropic exponent of the air" causality="parameter" variability="tunable">
      <Real unit="1" start="1.4" min="1.0" max="1.67"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.entrained_air.p_ref" valueReference="386" description="absolute pressure at which X0 is given" causality="parameter" variability="tunable">
      <Real unit="Pa" start="100000.0" min="10000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.enabled" valueReference="387" description="switches on the effect of the oil: oil heated by the plant&apos;s losses: C dT/dt = P_loss - (T - T_sur)/R_th; it thins (ASTM D341)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.inv_C" valueReference="388" description="inverse heat capacity 1/C of the oil and the parts it heats (0: the oil keeps T0)" causality="parameter" variability="tunable">
      <Real unit="K/J" start="0.005" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.R_th" valueReference="389" description="thermal resistance from the oil to the surroundings" causality="parameter" variability="tunable">
      <Real unit="K/W" start="1.0" min="0.0001" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.T_sur" valueReference="390" description="temperature of the surroundings" causality="parameter" variability="tunable">
      <Real unit="K" start="313.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.T0" valueReference="391" description="initial oil temperature" causality="parameter" variability="tunable">
      <Real unit="K" start="313.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.T" valueReference="392" description="oil temperature (its initial value while the heating effect is off)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.P_shed" valueReference="393" description="heat the oil sheds to the surroundings (0 while the heating effect is off)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="solver.rtol" valueReference="394" description="relative tolerance of the embedded integrator, used unless fmi2SetupExperiment defines one" causality="parameter" variability="fixed">
      <Real unit="1" start="1e-6" min="1e-12" max="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="rod.x" valueReference="395" description="position of rod (a state)" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rod.v" valueReference="396" description="speed of rod (a state)" causality="local" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_lugre.z" valueReference="397" description="mean bristle deflection of cylinder (a state)" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="friction.state.z" valueReference="398" description="mean bristle deflection of friction (a state)" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="acc_valve.state.opening_state" valueReference="399" description="opening of acc_valve (a state)" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(A.p)" valueReference="400" description="rate of change of A.p" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="4"/>
    </ScalarVariable>
    <ScalarVariable name="der(B.p)" valueReference="401" description="rate of change of B.p" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="5"/>
    </ScalarVariable>
    <ScalarVariable name="der(acc.p)" valueReference="402" description="rate of change of acc.p" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="6"/>
    </ScalarVariable>
    <ScalarVariable name="der(rod.x)" valueReference="403" description="rate of change of rod.x" causality="local" variability="continuous">
      <Real unit="m/s" derivative="396"/>
    </ScalarVariable>
    <ScalarVariable name="der(rod.v)" valueReference="404" description="rate of change of rod.v" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="397"/>
    </ScalarVariable>
    <ScalarVariable name="der(cylinder.friction_lugre.z)" valueReference="405" description="rate of change of cylinder.friction_lugre.z" causality="local" variability="continuous">
      <Real unit="m/s" derivative="398"/>
    </ScalarVariable>
    <ScalarVariable name="der(friction.state.z)" valueReference="406" description="rate of change of friction.state.z" causality="local" variability="continuous">
      <Real unit="m/s" derivative="399"/>
    </ScalarVariable>
    <ScalarVariable name="der(acc_valve.state.opening_state)" valueReference="407" description="rate of change of acc_valve.state.opening_state" causality="local" variability="continuous">
      <Real unit="1/s" derivative="400"/>
    </ScalarVariable>
    <ScalarVariable name="der(fluid.heating.T)" valueReference="408" description="rate of change of fluid.heating.T" causality="local" variability="continuous">
      <Real unit="K/s" derivative="393"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_supplied)" valueReference="409" description="rate of change of energy.E_supplied" causality="local" variability="continuous">
      <Real unit="W" derivative="69"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_regenerated)" valueReference="410" description="rate of change of energy.E_regenerated" causality="local" variability="continuous">
      <Real unit="W" derivative="70"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_delivered)" valueReference="411" description="rate of change of energy.E_delivered" causality="local" variability="continuous">
      <Real unit="W" derivative="71"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_assisted)" valueReference="412" description="rate of change of energy.E_assisted" causality="local" variability="continuous">
      <Real unit="W" derivative="72"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_loss)" valueReference="413" description="rate of change of energy.E_loss" causality="local" variability="continuous">
      <Real unit="W" derivative="73"/>
    </ScalarVariable>
    <ScalarVariable name="A.p_start" valueReference="414" description="initial absolute pressure of node A when a run restarts from a measured state; 0: none (p0 and the plant at rest decide)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="B.p_start" valueReference="415" description="initial absolute pressure of node B when a run restarts from a measured state; 0: none (p0 and the plant at rest decide)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="acc.p_start" valueReference="416" description="initial absolute pressure of node acc when a run restarts from a measured state; 0: none (p0 and the plant at rest decide)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rod.v_start" valueReference="417" description="initial speed of rod when a run restarts from a measured state (0: at rest)" causality="parameter" variability="fixed">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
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
      <Unknown index="82"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="89"/>
      <Unknown index="93"/>
      <Unknown index="96"/>
      <Unknown index="100"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="107"/>
      <Unknown index="111"/>
      <Unknown index="116"/>
      <Unknown index="120"/>
      <Unknown index="124"/>
      <Unknown index="127"/>
      <Unknown index="139"/>
      <Unknown index="161"/>
      <Unknown index="169"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="176"/>
      <Unknown index="180"/>
      <Unknown index="183"/>
      <Unknown index="187"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="194"/>
      <Unknown index="198"/>
      <Unknown index="203"/>
      <Unknown index="207"/>
      <Unknown index="211"/>
      <Unknown index="214"/>
      <Unknown index="226"/>
      <Unknown index="248"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="274"/>
      <Unknown index="279"/>
      <Unknown index="283"/>
      <Unknown index="296"/>
      <Unknown index="308"/>
      <Unknown index="315"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
    </Outputs>
    <Derivatives>
      <Unknown index="401"/>
      <Unknown index="402"/>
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
      <Unknown index="82"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="89"/>
      <Unknown index="93"/>
      <Unknown index="96"/>
      <Unknown index="100"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="107"/>
      <Unknown index="111"/>
      <Unknown index="116"/>
      <Unknown index="120"/>
      <Unknown index="124"/>
      <Unknown index="127"/>
      <Unknown index="139"/>
      <Unknown index="161"/>
      <Unknown index="169"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="176"/>
      <Unknown index="180"/>
      <Unknown index="183"/>
      <Unknown index="187"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="194"/>
      <Unknown index="198"/>
      <Unknown index="203"/>
      <Unknown index="207"/>
      <Unknown index="211"/>
      <Unknown index="214"/>
      <Unknown index="226"/>
      <Unknown index="248"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="274"/>
      <Unknown index="279"/>
      <Unknown index="283"/>
      <Unknown index="296"/>
      <Unknown index="308"/>
      <Unknown index="315"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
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
