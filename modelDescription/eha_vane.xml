<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="eha_vane" guid="{6e9ff5fb-234d-25ea-d8ab-2288a3ec5d25}" description="EHA module: servo motor with cascade control, fixed-displacement vane pump immersed in its tank, balanced jack, check and relief valves" generationTool="eha 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="8">
  <ModelExchange modelIdentifier="eha_vane" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="eha_vane" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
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
    <Unit name="Pa.s">
      <BaseUnit kg="1" m="-1" s="-1"/>
    </Unit>
    <Unit name="Pa/m">
      <BaseUnit kg="1" m="-2" s="-2"/>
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
    <Unit name="rad/(s.Pa)">
      <BaseUnit kg="-1" m="1" s="1" rad="1"/>
    </Unit>
    <Unit name="rad/(s2.Pa)">
      <BaseUnit kg="-1" m="1" rad="1"/>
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
  <DefaultExperiment startTime="0.0" stopTime="5.0" tolerance="1e-6" stepSize="0.001"/>
  <VendorAnnotations>
    <Tool name="eha">
      <Annotations>
        <Effect name="pump.leak_laminar" switch="pump.leak_laminar.enabled" magnitude="pump.leak_laminar.K" fit="pump.leak_laminar.K"/>
        <Effect name="pump.leak_speed" switch="pump.leak_speed.enabled" magnitude="pump.leak_speed.C" fit="pump.leak_speed.C"/>
        <Effect name="pump.torque_coulomb" switch="pump.torque_coulomb.enabled" magnitude="pump.torque_coulomb.T_c" fit="pump.torque_coulomb.T_c"/>
        <Effect name="pump.torque_viscous" switch="pump.torque_viscous.enabled" magnitude="pump.torque_viscous.B" fit="pump.torque_viscous.B"/>
        <Effect name="pump.torque_pressure_abs" switch="pump.torque_pressure_abs.enabled" magnitude="pump.torque_pressure_abs.K_m" fit="pump.torque_pressure_abs.K_m"/>
        <Effect name="pump.leak_motoring" switch="pump.leak_motoring.enabled" magnitude="pump.leak_motoring.K_m" fit="pump.leak_motoring.K_m"/>
        <Effect name="pump.leak_laminar_mu" switch="pump.leak_laminar_mu.enabled" magnitude="pump.leak_laminar_mu.K_mu" fit="pump.leak_laminar_mu.K_mu"/>
        <Effect name="pump.leak_turbulent" switch="pump.leak_turbulent.enabled" magnitude="pump.leak_turbulent.K_t" fit="pump.leak_turbulent.K_t"/>
        <Effect name="pump.leak_regression" switch="pump.leak_regression.enabled" magnitude="pump.leak_regression.alpha0" fit="pump.leak_regression.alpha0 pump.leak_regression.beta1 pump.leak_regression.beta2 pump.leak_regression.beta3"/>
        <Effect name="pump.torque_viscous_mu" switch="pump.torque_viscous_mu.enabled" magnitude="pump.torque_viscous_mu.K_v" fit="pump.torque_viscous_mu.K_v"/>
        <Effect name="pump.torque_stribeck" switch="pump.torque_stribeck.enabled" magnitude="pump.torque_stribeck.T_s" fit="pump.torque_stribeck.T_s pump.torque_stribeck.w_s"/>
        <Effect name="pump.torque_pressure" switch="pump.torque_pressure.enabled" magnitude="pump.torque_pressure.c_p" fit="pump.torque_pressure.c_p"/>
        <Effect name="pump.torque_hydrodynamic" switch="pump.torque_hydrodynamic.enabled" magnitude="pump.torque_hydrodynamic.K_h" fit="pump.torque_hydrodynamic.K_h"/>
        <Effect name="pump.leak_table" switch="pump.leak_table.enabled" magnitude="pump.leak_table.K" fit="pump.leak_table.K pump.leak_table.s0 pump.leak_table.s1 pump.leak_table.s2 pump.leak_table.s3 pump.leak_table.s4 pump.leak_table.s5 pump.leak_table.s6 pump.leak_table.s7"/>
        <Effect name="pump.torque_loss_table" switch="pump.torque_loss_table.enabled" magnitude="pump.torque_loss_table.T_0" fit="pump.torque_loss_table.T_0 pump.torque_loss_table.s0 pump.torque_loss_table.s1 pump.torque_loss_table.s2 pump.torque_loss_table.s3 pump.torque_loss_table.s4 pump.torque_loss_table.s5 pump.torque_loss_table.s6 pump.torque_loss_table.s7 pump.torque_loss_table.r0 pump.torque_loss_table.r1 pump.torque_loss_table.r2 pump.torque_loss_table.r3 pump.torque_loss_table.r4 pump.torque_loss_table.r5 pump.torque_loss_table.r6 pump.torque_loss_table.r7"/>
        <Effect name="jack.friction_viscous" switch="jack.friction_viscous.enabled" magnitude="jack.friction_viscous.b" fit="jack.friction_viscous.b"/>
        <Effect name="jack.leak_internal" switch="jack.leak_internal.enabled" magnitude="jack.leak_internal.K" fit="jack.leak_internal.K"/>
        <Effect name="jack.leak_rod_seal" switch="jack.leak_rod_seal.enabled" magnitude="jack.leak_rod_seal.K" fit="jack.leak_rod_seal.K"/>
        <Effect name="jack.friction_coulomb" switch="jack.friction_coulomb.enabled" magnitude="jack.friction_coulomb.F_c" fit="jack.friction_coulomb.F_c"/>
        <Effect name="jack.friction_stribeck" switch="jack.friction_stribeck.enabled" magnitude="jack.friction_stribeck.F_s" fit="jack.friction_stribeck.F_s jack.friction_stribeck.v_s"/>
        <Effect name="jack.friction_pressure" switch="jack.friction_pressure.enabled" magnitude="jack.friction_pressure.k_pf" fit="jack.friction_pressure.k_pf"/>
        <Effect name="jack.friction_table" switch="jack.friction_table.enabled" magnitude="jack.friction_table.F_0" fit="jack.friction_table.F_0 jack.friction_table.s0 jack.friction_table.s1 jack.friction_table.s2 jack.friction_table.s3 jack.friction_table.s4 jack.friction_table.s5 jack.friction_table.s6 jack.friction_table.s7"/>
        <Effect name="jack.leak_table" switch="jack.leak_table.enabled" magnitude="jack.leak_table.K" fit="jack.leak_table.K jack.leak_table.s0 jack.leak_table.s1 jack.leak_table.s2 jack.leak_table.s3 jack.leak_table.s4 jack.leak_table.s5 jack.leak_table.s6 jack.leak_table.s7"/>
        <Effect name="jack.friction_lugre" switch="jack.friction_lugre.enabled" magnitude="jack.friction_lugre.F_c" fit="jack.friction_lugre.F_c jack.friction_lugre.r_s"/>
        <Effect name="check_A.leak_laminar" switch="check_A.leak_laminar.enabled" magnitude="check_A.leak_laminar.K" fit="check_A.leak_laminar.K"/>
        <Effect name="check_B.leak_laminar" switch="check_B.leak_laminar.enabled" magnitude="check_B.leak_laminar.K" fit="check_B.leak_laminar.K"/>
        <Effect name="relief_A.leak_laminar" switch="relief_A.leak_laminar.enabled" magnitude="relief_A.leak_laminar.K" fit="relief_A.leak_laminar.K"/>
        <Effect name="relief_B.leak_laminar" switch="relief_B.leak_laminar.enabled" magnitude="relief_B.leak_laminar.K" fit="relief_B.leak_laminar.K"/>
        <Effect name="fluid.entrained_air" switch="fluid.entrained_air.enabled" magnitude="fluid.entrained_air.X0" fit="fluid.entrained_air.X0"/>
        <Effect name="fluid.heating" switch="fluid.heating.enabled" magnitude="fluid.heating.inv_C" fit="fluid.heating.inv_C"/>
        <PlantParameter name="servo.J"/>
        <PlantParameter name="servo.B"/>
        <PlantParameter name="servo.T_max"/>
        <PlantParameter name="servo.K_x"/>
        <PlantParameter name="servo.K_pp"/>
        <PlantParameter name="servo.K_ip"/>
        <PlantParameter name="servo.K_pw"/>
        <PlantParameter name="servo.K_iw"/>
        <PlantParameter name="pump.D"/>
        <PlantParameter name="jack.d_piston"/>
        <PlantParameter name="jack.d_rod"/>
        <PlantParameter name="jack.stroke"/>
        <PlantParameter name="jack.V_a0"/>
        <PlantParameter name="jack.V_b0"/>
        <PlantParameter name="jack.mass"/>
        <PlantParameter name="jack.x0"/>
        <PlantParameter name="jack.d_rod_a"/>
        <PlantParameter name="tank.p"/>
        <PlantParameter name="check_A.p_crack"/>
        <PlantParameter name="check_A.gain"/>
        <PlantParameter name="check_B.p_crack"/>
        <PlantParameter name="check_B.gain"/>
        <PlantParameter name="relief_A.p_set"/>
        <PlantParameter name="relief_A.gain"/>
        <PlantParameter name="relief_B.p_set"/>
        <PlantParameter name="relief_B.gain"/>
        <PlantParameter name="fluid.beta_oil"/>
        <PlantParameter name="fluid.density"/>
        <PlantParameter name="fluid.temperature"/>
        <EnergyCounters switch="energy.enabled" outputs="energy.E_stored energy.eta_cycle energy.E_supplied energy.E_regenerated energy.E_delivered energy.E_assisted energy.E_loss"/>
      </Annotations>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="servo.x_ref" valueReference="0" description="rod position set point (control = position)" causality="input" variability="continuous">
      <Real unit="m" start="0.0" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.load_force" valueReference="1" description="external load on the rod, + opposing extension" causality="input" variability="continuous">
      <Real unit="N" start="0.0" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="A.p" valueReference="2" description="absolute pressure of node A" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="B.p" valueReference="3" description="absolute pressure of node B" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="R.p" valueReference="4" description="absolute pressure of node R" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="A.beta" valueReference="5" description="effective bulk modulus of the oil at node A (with entrained air, if on)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="B.beta" valueReference="6" description="effective bulk modulus of the oil at node B (with entrained air, if on)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="R.beta" valueReference="7" description="effective bulk modulus of the oil at node R (with entrained air, if on)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="servo.torque" valueReference="8" description="motor torque after the limit (servo)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="servo.speed" valueReference="9" description="shaft speed (servo)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="servo.p_load" valueReference="10" description="measured load pressure p_a - p_b (servo)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="servo.speed_set" valueReference="11" description="speed set point of the speed loop (servo)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="servo.pressure_set" valueReference="12" description="load pressure set point of the pressure loop (servo)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="servo.P_shaft" valueReference="13" description="mechanical power of the motor torque (servo)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="servo.P_loss" valueReference="14" description="power dissipated in servo" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump.q" valueReference="15" description="net flow from a to b (geometric flow minus leakage) (pump)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.q_leak" valueReference="16" description="total leakage from b back to a (pump)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque" valueReference="17" description="torque the unit takes from its shaft (negative when it drives the shaft) (pump)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.speed" valueReference="18" description="shaft speed (pump)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.P_hyd" valueReference="19" description="hydraulic power q (p_b - p_a) delivered (pump)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump.P_shaft" valueReference="20" description="mechanical power torque * speed taken from the shaft (pump)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump.P_leak" valueReference="21" description="power lost to leakage, q_leak (p_b - p_a) (pump)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump.P_friction" valueReference="22" description="power lost to the friction torques, their sum times the speed (pump)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump.dp" valueReference="23" description="pressure rise p_b - p_a across the unit (its load) (pump)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pump.P_loss" valueReference="24" description="power dissipated in pump" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="jack.x" valueReference="25" description="rod position from the retracted stop (jack)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="jack.v" valueReference="26" description="rod velocity, + extending (jack)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="jack.F_pressure" valueReference="27" description="pressure force on the piston, + extending (jack)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="jack.F_friction" valueReference="28" description="friction force of the enabled terms, + opposing extension (jack)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="jack.F_end" valueReference="29" description="end-stop force, + extending (jack)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="jack.P_cylinder" valueReference="30" description="power of the chamber pressures on the piston, F_pressure v (jack)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="jack.P_loss" valueReference="31" description="power dissipated in jack" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="tank.P_loss" valueReference="32" description="power dissipated in tank" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="check_A.q" valueReference="33" description="flow from a to b (check_A)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="check_A.P_loss" valueReference="34" description="power dissipated in check_A" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="check_B.q" valueReference="35" description="flow from a to b (check_B)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="check_B.P_loss" valueReference="36" description="power dissipated in check_B" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.q" valueReference="37" description="flow from a to b (relief_A)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.P_loss" valueReference="38" description="power dissipated in relief_A" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.q" valueReference="39" description="flow from a to b (relief_B)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.P_loss" valueReference="40" description="power dissipated in relief_B" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.enabled" valueReference="41" description="integrates the energy counters energy.E_* (and so E_stored and eta_cycle); the powers and losses are outputs either way" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="energy.P_supplied" valueReference="42" description="power the drives supply (negative: regenerating)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.P_delivered" valueReference="43" description="power delivered to external loads (negative: the loads drive)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.P_loss" valueReference="44" description="power dissipated in all components" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_stored" valueReference="45" description="energy stored since the start (kinetic, height, gas, oil): supplied - regenerated - delivered + assisted - loss (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.eta_cycle" valueReference="46" description="cycle efficiency: (E_delivered + E_regenerated) / (E_supplied + E_assisted), useful out over in for resistive and assistive phases (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_supplied" valueReference="47" description="energy the drives supplied while motoring (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_regenerated" valueReference="48" description="energy the drives took back while regenerating (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_delivered" valueReference="49" description="energy delivered to external loads (resistive phases) (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_assisted" valueReference="50" description="energy external loads gave to the plant (assistive phases) (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_loss" valueReference="51" description="energy dissipated in the components (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="servo.J" valueReference="52" description="rotor inertia" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.002" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="servo.B" valueReference="53" description="viscous loss of the rotor" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="servo.T_max" valueReference="54" description="torque limit" causality="parameter" variability="fixed">
      <Real unit="N.m" start="30.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="servo.K_x" valueReference="55" description="position loop gain: load pressure set point per position error" causality="parameter" variability="fixed">
      <Real unit="Pa/m" start="136000000.0" min="0.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="servo.K_pp" valueReference="56" description="pressure loop proportional gain" causality="parameter" variability="fixed">
      <Real unit="rad/(s.Pa)" start="0.000162" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="servo.K_ip" valueReference="57" description="pressure loop integral gain" causality="parameter" variability="fixed">
      <Real unit="rad/(s2.Pa)" start="0.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="servo.K_pw" valueReference="58" description="speed loop proportional gain" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.6" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="servo.K_iw" valueReference="59" description="speed loop integral gain" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" start="18.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.D" valueReference="60" description="geometric displacement per revolution" causality="parameter" variability="fixed">
      <Real unit="m3/rev" start="6e-6" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar.enabled" valueReference="61" description="switches on the effect of pump: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar.K" valueReference="62" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="5e-13" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar.q" valueReference="63" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar.q_visc" valueReference="64" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_speed.enabled" valueReference="65" description="switches on the effect of pump: speed-dependent leakage C |w| dp across the unit" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_speed.C" valueReference="66" description="leakage coefficient per unit of shaft speed" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa.rad/s)" start="5e-15" min="0.0" max="1e-9"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_speed.q" valueReference="67" description="speed-dependent leakage C |w| dp across the unit (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_coulomb.enabled" valueReference="68" description="switches on the effect of pump: Coulomb friction torque T_c tanh(w / w_c)" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_coulomb.T_c" valueReference="69" description="Coulomb friction torque" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.05" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_coulomb.w_c" valueReference="70" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_coulomb.T" valueReference="71" description="Coulomb friction torque T_c tanh(w / w_c) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous.enabled" valueReference="72" description="switches on the effect of pump: viscous friction torque B w" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous.B" valueReference="73" description="viscous friction coefficient" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" start="0.0001" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous.T" valueReference="74" description="viscous friction torque B w (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous.T_visc" valueReference="75" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure_abs.enabled" valueReference="76" description="switches on the effect of pump: friction torque proportional to the pressure difference, K_m |dp| tanh(w / w_c) (K_m = c_p D)" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure_abs.K_m" valueReference="77" description="torque per pressure difference" causality="parameter" variability="tunable">
      <Real unit="m3/rad" start="1.9e-8" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure_abs.w_c" valueReference="78" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure_abs.T" valueReference="79" description="friction torque proportional to the pressure difference, K_m |dp| tanh(w / w_c) (K_m = c_p D) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_motoring.enabled" valueReference="80" description="switches on the effect of pump: two-quadrant pumping: where the pressure would drive the unit as a motor (w dp &lt; 0) it bypasses K_m dp, opening over the motoring speed w_c" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_motoring.K_m" valueReference="81" description="bypass coefficient of the unit driven as a motor" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="1e-10" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_motoring.w_c" valueReference="82" description="motoring speed over which the bypass opens" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="2.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_motoring.q" valueReference="83" description="two-quadrant pumping: where the pressure would drive the unit as a motor (w dp &lt; 0) it bypasses K_m dp, opening over the motoring speed w_c (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar_mu.enabled" valueReference="84" description="switches on the effect of pump: laminar leakage K_mu dp / mu, growing as the oil thins with temperature" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar_mu.K_mu" valueReference="85" description="leakage coefficient times the dynamic viscosity" causality="parameter" variability="tunable">
      <Real unit="m3" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar_mu.q" valueReference="86" description="laminar leakage K_mu dp / mu, growing as the oil thins with temperature (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_turbulent.enabled" valueReference="87" description="switches on the effect of pump: turbulent (square-root) leakage K_t dp / sqrt(|dp| + dp_s) across the unit" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_turbulent.K_t" valueReference="88" description="turbulent leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa0.5)" start="0.0" min="0.0" max="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_turbulent.dp_s" valueReference="89" description="pressure below which the square root becomes linear" causality="parameter" variability="tunable">
      <Real unit="Pa" start="10000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_turbulent.q" valueReference="90" description="turbulent (square-root) leakage K_t dp / sqrt(|dp| + dp_s) across the unit (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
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
    <ScalarVariable name="pump.torque_viscous_mu.enabled" valueReference="98" description="switches on the effect of pump: viscous friction torque K_v mu w, proportional to the oil&apos;s dynamic viscosity" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous_mu.K_v" valueReference="99" description="viscous loss per viscosity (torque / (mu w))" causality="parameter" variability="tunable">
      <Real unit="m3" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous_mu.T" valueReference="100" description="viscous friction torque K_v mu w, proportional to the oil&apos;s dynamic viscosity (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_stribeck.enabled" valueReference="101" description="switches on the effect of pump: Stribeck breakaway torque T_s exp(-(w/w_s)^2) tanh(w / w_c) on top of Coulomb" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_stribeck.T_s" valueReference="102" description="breakaway torque above Coulomb" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_stribeck.w_s" valueReference="103" description="Stribeck speed" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="5.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_stribeck.w_c" valueReference="104" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="0.5" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_stribeck.T" valueReference="105" description="Stribeck breakaway torque T_s exp(-(w/w_s)^2) tanh(w / w_c) on top of Coulomb (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure.enabled" valueReference="106" description="switches on the effect of pump: friction torque proportional to the pressure load, c_p D |dp| tanh(w / w_c): a fraction of the unit&apos;s ideal torque" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure.c_p" valueReference="107" description="friction torque as a fraction of the ideal torque D |dp|" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure.w_c" valueReference="108" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure.T" valueReference="109" description="friction torque proportional to the pressure load, c_p D |dp| tanh(w / w_c): a fraction of the unit&apos;s ideal torque (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_hydrodynamic.enabled" valueReference="110" description="switches on the effect of pump: hydrodynamic (churning) torque K_h w |w|" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_hydrodynamic.K_h" valueReference="111" description="torque per speed squared" causality="parameter" variability="tunable">
      <Real unit="N.m.s2/rad2" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_hydrodynamic.T" valueReference="112" description="hydrodynamic (churning) torque K_h w |w| (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.enabled" valueReference="113" description="switches on the effect of pump: leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.K" valueReference="114" description="leakage coefficient the slopes are relative to" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s0" valueReference="115" description="slope relative to the magnitude, from this knot on at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s1" valueReference="116" description="slope relative to the magnitude, from this knot on at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s2" valueReference="117" description="slope relative to the magnitude, from this knot on at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s3" valueReference="118" description="slope relative to the magnitude, from this knot on at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s4" valueReference="119" description="slope relative to the magnitude, from this knot on at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s5" valueReference="120" description="slope relative to the magnitude, from this knot on at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s6" valueReference="121" description="slope relative to the magnitude, from this knot on at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s7" valueReference="122" description="slope relative to the magnitude, from this knot on at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.dp_span" valueReference="123" description="pressure difference of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="Pa" start="20000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.q" valueReference="124" description="leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2 (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.enabled" valueReference="125" description="switches on the effect of pump: friction torque over the shaft&apos;s speed and the unit&apos;s pressure load, T_0 tanh(w / w_c) [L(|w|) + |dp| / dp_span M(|w|)], L through s0..s7 and M through r0..r7 at the knots w_span (k/7)^2 (no load away from a pump or motor)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.T_0" valueReference="126" description="torque scale of the curve" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s0" valueReference="127" description="level relative to the magnitude at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s1" valueReference="128" description="level relative to the magnitude at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s2" valueReference="129" description="level relative to the magnitude at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s3" valueReference="130" description="level relative to the magnitude at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s4" valueReference="131" description="level relative to the magnitude at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s5" valueReference="132" description="level relative to the magnitude at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s6" valueReference="133" description="level relative to the magnitude at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s7" valueReference="134" description="level relative to the magnitude at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.r0" valueReference="135" description="excess at the load dp_span relative to the magnitude, at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.r1" valueReference="136" description="excess at the load dp_span relative to the magnitude, at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.r2" valueReference="137" description="excess at the load dp_span relative to the magnitude, at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.r3" valueReference="138" description="excess at the load dp_span relative to the magnitude, at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.r4" valueReference="139" description="excess at the load dp_span relative to the magnitude, at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.r5" valueReference="140" description="excess at the load dp_span relative to the magnitude, at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.r6" valueReference="141" description="excess at the load dp_span relative to the magnitude, at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.r7" valueReference="142" description="excess at the load dp_span relative to the magnitude, at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.w_span" valueReference="143" description="speed of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="300.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.dp_span" valueReference="144" description="pressure load at which the load curve M holds: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="Pa" start="20000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.w_c" valueReference="145" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.T" valueReference="146" description="friction torque over the shaft&apos;s speed and the unit&apos;s pressure load, T_0 tanh(w / w_c) [L(|w|) + |dp| / dp_span M(|w|)], L through s0..s7 and M through r0..r7 at the knots w_span (k/7)^2 (no load away from a pump or motor) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="jack.d_piston" valueReference="147" description="piston diameter" causality="parameter" variability="fixed">
      <Real unit="m" start="0.05" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.d_rod" valueReference="148" description="rod diameter" causality="parameter" variability="fixed">
      <Real unit="m" start="0.025" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.stroke" valueReference="149" description="stroke" causality="parameter" variability="fixed">
      <Real unit="m" start="0.2" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.V_a0" valueReference="150" description="dead volume of chamber A at x = 0 (with its hose)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.0001" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.V_b0" valueReference="151" description="dead volume of chamber B at x = stroke (with its hose)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.0001" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.mass" valueReference="152" description="moving mass of piston, rod and the load carried by it" causality="parameter" variability="fixed">
      <Real unit="kg" start="500.0" min="0.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.x0" valueReference="153" description="initial rod position" causality="parameter" variability="fixed">
      <Real unit="m" start="0.1" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.k_stop" valueReference="154" description="end-stop stiffness (0: no stops, or an end_stops part)" causality="parameter" variability="fixed">
      <Real unit="N/m" start="100000000.0" min="0.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.d_stop" valueReference="155" description="end-stop damping" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="100000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.d_rod_a" valueReference="156" description="diameter of a second rod through chamber A (0: single-rod cylinder)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.025" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_viscous.enabled" valueReference="157" description="switches on the effect of jack: viscous friction force b v" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_viscous.b" valueReference="158" description="viscous friction coefficient" causality="parameter" variability="tunable">
      <Real unit="N.s/m" start="2000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_viscous.F" valueReference="159" description="viscous friction force b v (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_viscous.F_visc" valueReference="160" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="jack.leak_internal.enabled" valueReference="161" description="switches on the effect of jack: laminar leakage K (p_a - p_b) across the piston" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="jack.leak_internal.K" valueReference="162" description="laminar leakage coefficient across the piston" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="jack.leak_internal.q" valueReference="163" description="laminar leakage K (p_a - p_b) across the piston (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="jack.leak_internal.q_visc" valueReference="164" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="jack.leak_rod_seal.enabled" valueReference="165" description="switches on the effect of jack: laminar leakage K (p_b - p_atm) past the rod seal, lost to the outside" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="jack.leak_rod_seal.K" valueReference="166" description="laminar leakage coefficient of the rod seal" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="jack.leak_rod_seal.q" valueReference="167" description="laminar leakage K (p_b - p_atm) past the rod seal, lost to the outside (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="jack.leak_rod_seal.q_visc" valueReference="168" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_coulomb.enabled" valueReference="169" description="switches on the effect of jack: Coulomb friction force F_c tanh(v / v_c)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_coulomb.F_c" valueReference="170" description="Coulomb friction force" causality="parameter" variability="tunable">
      <Real unit="N" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_coulomb.v_c" valueReference="171" description="velocity that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="m/s" start="0.001" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_coulomb.F" valueReference="172" description="Coulomb friction force F_c tanh(v / v_c) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_stribeck.enabled" valueReference="173" description="switches on the effect of jack: Stribeck breakaway force F_s exp(-(v/v_s)^2) tanh(v / v_c) on top of Coulomb" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_stribeck.F_s" valueReference="174" description="breakaway force above Coulomb" causality="parameter" variability="tunable">
      <Real unit="N" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_stribeck.v_s" valueReference="175" description="Stribeck velocity, over which the excess decays" causality="parameter" variability="tunable">
      <Real unit="m/s" start="0.005" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_stribeck.v_c" valueReference="176" description="velocity that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="m/s" start="0.001" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_stribeck.F" valueReference="177" description="Stribeck breakaway force F_s exp(-(v/v_s)^2) tanh(v / v_c) on top of Coulomb (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_pressure.enabled" valueReference="178" description="switches on the effect of jack: seal friction growing with the chamber pressures, k_pf ((p_a - p_atm) + (p_b - p_atm)) tanh(v / v_c)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_pressure.k_pf" valueReference="179" description="friction force per pascal of gauge chamber pressure" causality="parameter" variability="tunable">
      <Real unit="N/Pa" start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_pressure.v_c" valueReference="180" description="velocity that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="m/s" start="0.001" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_pressure.F" valueReference="181" description="seal friction growing with the chamber pressures, k_pf ((p_a - p_atm) + (p_b - p_atm)) tanh(v / v_c) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_table.enabled" valueReference="182" description="switches on the effect of jack: friction force over the rod&apos;s speed, F_0 tanh(v / v_c) L(|v|), L piecewise linear through s0..s7 at the knots v_span (k/7)^2" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_table.F_0" valueReference="183" description="force scale of the curve" causality="parameter" variability="tunable">
      <Real unit="N" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_table.s0" valueReference="184" description="level relative to the magnitude at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_table.s1" valueReference="185" description="level relative to the magnitude at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_table.s2" valueReference="186" description="level relative to the magnitude at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_table.s3" valueReference="187" description="level relative to the magnitude at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_table.s4" valueReference="188" description="level relative to the magnitude at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_table.s5" valueReference="189" description="level relative to the magnitude at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_table.s6" valueReference="190" description="level relative to the magnitude at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_table.s7" valueReference="191" description="level relative to the magnitude at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_table.v_span" valueReference="192" description="speed of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="m/s" start="0.1" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_table.v_c" valueReference="193" description="velocity that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="m/s" start="0.001" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_table.F" valueReference="194" description="friction force over the rod&apos;s speed, F_0 tanh(v / v_c) L(|v|), L piecewise linear through s0..s7 at the knots v_span (k/7)^2 (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="jack.leak_table.enabled" valueReference="195" description="switches on the effect of jack: leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="jack.leak_table.K" valueReference="196" description="leakage coefficient the slopes are relative to" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="jack.leak_table.s0" valueReference="197" description="slope relative to the magnitude, from this knot on at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.leak_table.s1" valueReference="198" description="slope relative to the magnitude, from this knot on at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.leak_table.s2" valueReference="199" description="slope relative to the magnitude, from this knot on at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.leak_table.s3" valueReference="200" description="slope relative to the magnitude, from this knot on at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.leak_table.s4" valueReference="201" description="slope relative to the magnitude, from this knot on at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.leak_table.s5" valueReference="202" description="slope relative to the magnitude, from this knot on at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.leak_table.s6" valueReference="203" description="slope relative to the magnitude, from this knot on at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.leak_table.s7" valueReference="204" description="slope relative to the magnitude, from this knot on at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.leak_table.dp_span" valueReference="205" description="pressure difference of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="Pa" start="20000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.leak_table.q" valueReference="206" description="leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2 (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_lugre.enabled" valueReference="207" description="switches on the effect of jack: LuGre friction force sigma0 z + sigma1 dz/dt, dz/dt = v - sigma0 |v| z / g(v), g = F_c (1 + (r_s - 1) exp(-(v/v_s)^2)): presliding, Stribeck curve, frictional lag" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_lugre.F_c" valueReference="208" description="Coulomb force" causality="parameter" variability="tunable">
      <Real unit="N" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_lugre.r_s" valueReference="209" description="static (breakaway) over Coulomb force, F_s / F_c" causality="parameter" variability="tunable">
      <Real unit="1" start="1.5" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_lugre.v_s" valueReference="210" description="Stribeck velocity" causality="parameter" variability="tunable">
      <Real unit="m/s" start="0.001" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_lugre.sigma0" valueReference="211" description="bristle stiffness" causality="parameter" variability="tunable">
      <Real unit="N/m" start="30000000.0" min="0.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_lugre.sigma1" valueReference="212" description="bristle damping" causality="parameter" variability="tunable">
      <Real unit="N.s/m" start="5480.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_lugre.F" valueReference="213" description="LuGre friction force sigma0 z + sigma1 dz/dt, dz/dt = v - sigma0 |v| z / g(v), g = F_c (1 + (r_s - 1) exp(-(v/v_s)^2)): presliding, Stribeck curve, frictional lag (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tank.p" valueReference="214" description="absolute pressure of the reservoir" causality="parameter" variability="fixed">
      <Real unit="Pa" start="100000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="check_A.p_crack" valueReference="215" description="cracking pressure difference" causality="parameter" variability="fixed">
      <Real unit="Pa" start="30000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="check_A.gain" valueReference="216" description="flow gain above cracking" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="check_A.leak_laminar.enabled" valueReference="217" description="switches on the effect of check_A: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="check_A.leak_laminar.K" valueReference="218" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="check_A.leak_laminar.q" valueReference="219" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="check_A.leak_laminar.q_visc" valueReference="220" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="check_B.p_crack" valueReference="221" description="cracking pressure difference" causality="parameter" variability="fixed">
      <Real unit="Pa" start="30000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="check_B.gain" valueReference="222" description="flow gain above cracking" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="check_B.leak_laminar.enabled" valueReference="223" description="switches on the effect of check_B: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="check_B.leak_laminar.K" valueReference="224" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="check_B.leak_laminar.q" valueReference="225" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="check_B.leak_laminar.q_visc" valueReference="226" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.p_set" valueReference="227" description="setting (pressure difference)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="20000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.gain" valueReference="228" description="flow gain above the setting" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.leak_laminar.enabled" valueReference="229" description="switches on the effect of relief_A: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.leak_laminar.K" valueReference="230" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.leak_laminar.q" valueReference="231" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.leak_laminar.q_visc" valueReference="232" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.p_set" valueReference="233" description="setting (pressure difference)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="20000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.gain" valueReference="234" description="flow gain above the setting" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.leak_laminar.enabled" valueReference="235" description="switches on the effect of relief_B: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.leak_laminar.K" valueReference="236" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.leak_laminar.q" valueReference="237" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.leak_laminar.q_visc" valueReference="238" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="A.p0" valueReference="239" description="initial absolute pressure of node A" causality="parameter" variability="fixed">
      <Real unit="Pa" start="2000000.0" min="1000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="B.p0" valueReference="240" description="initial absolute pressure of node B" causality="parameter" variability="fixed">
      <Real unit="Pa" start="2000000.0" min="1000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.beta_oil" valueReference="241" description="bulk modulus of the oil without air" causality="parameter" variability="tunable">
      <Real unit="Pa" start="1500000000.0" min="10000000.0" max="10000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.density" valueReference="242" description="oil density at the reference temperature" causality="parameter" variability="tunable">
      <Real unit="kg/m3" start="870.0" min="500.0" max="2000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.expansion" valueReference="243" description="volumetric thermal expansion of the oil" causality="parameter" variability="tunable">
      <Real unit="1/K" start="0.0007" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.temperature" valueReference="244" description="reference temperature: the oil&apos;s, unless it heats, and the one at which the viscosity-dependent coefficients hold" causality="parameter" variability="tunable">
      <Real unit="K" start="313.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.nu_1" valueReference="245" description="kinematic viscosity at T_1 (ASTM D341 through two points)" causality="parameter" variability="tunable">
      <Real unit="m2/s" start="4.6e-5" min="1e-6" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.T_1" valueReference="246" description="temperature of nu_1" causality="parameter" variability="tunable">
      <Real unit="K" start="313.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.nu_2" valueReference="247" description="kinematic viscosity at T_2" causality="parameter" variability="tunable">
      <Real unit="m2/s" start="6.8e-6" min="1e-6" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.T_2" valueReference="248" description="temperature of nu_2" causality="parameter" variability="tunable">
      <Real unit="K" start="373.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.entrained_air.enabled" valueReference="249" description="switches on the effect of the oil: entrained air in the oil (Nykanen bulk modulus, floored at 1e-3 beta_oil)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.entrained_air.X0" valueReference="250" description="volume fraction of free air at p_ref" causality="parameter" variability="tunable">
      <Real unit="1" start="0.02" min="0.0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.entrained_air.n_air" valueReference="251" description="polytropic exponent of the air" causality="parameter" variability="tunable">
      <Real unit="1" start="1.4" min="1.0" max="1.67"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.entrained_air.p_ref" valueReference="252" description="absolute pressure at which X0 is given" causality="parameter" variability="tunable">
      <Real unit="Pa" start="100000.0" min="10000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.enabled" valueReference="253" description="switches on the effect of the oil: oil heated by the plant&apos;s losses: C dT/dt = P_loss - (T - T_sur)/R_th; it thins (ASTM D341)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.inv_C" valueReference="254" description="inverse heat capacity 1/C of the oil and the parts it heats (0: the oil keeps T0)" causality="parameter" variability="tunable">
      <Real unit="K/J" start="0.005" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.R_th" valueReference="255" description="thermal resistance from the oil to the surroundings" causality="parameter" variability="tunable">
      <Real unit="K/W" start="1.0" min="0.0001" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.T_sur" valueReference="256" description="temperature of the surroundings" causality="parameter" variability="tunable">
      <Real unit="K" start="313.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.T0" valueReference="257" description="initial oil temperature" causality="parameter" variability="tunable">
      <Real unit="K" start="313.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.T" valueReference="258" description="oil temperature (its initial value while the heating effect is off)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.P_shed" valueReference="259" description="heat the oil sheds to the surroundings (0 while the heating effect is off)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="solver.rtol" valueReference="260" description="relative tolerance of the embedded integrator, used unless fmi2SetupExperiment defines one" causality="parameter" variability="fixed">
      <Real unit="1" start="1e-6" min="1e-12" max="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="shaft.w" valueReference="261" description="speed of shaft (a state)" causality="local" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rod.x" valueReference="262" description="position of rod (a state)" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rod.v" valueReference="263" description="speed of rod (a state)" causality="local" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="servo.state.int_pressure" valueReference="264" description="integral of the pressure error of servo (a state)" causality="local" variability="continuous">
      <Real unit="Pa.s"/>
    </ScalarVariable>
    <ScalarVariable name="servo.state.int_speed" valueReference="265" description="integral of the speed error of servo (a state)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="jack.friction_lugre.z" valueReference="266" description="mean bristle deflection of jack (a state)" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="der(A.p)" valueReference="267" description="rate of change of A.p" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="3"/>
    </ScalarVariable>
    <ScalarVariable name="der(B.p)" valueReference="268" description="rate of change of B.p" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="4"/>
    </ScalarVariable>
    <ScalarVariable name="der(shaft.w)" valueReference="269" description="rate of change of shaft.w" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="262"/>
    </ScalarVariable>
    <ScalarVariable name="der(rod.x)" valueReference="270" description="rate of change of rod.x" causality="local" variability="continuous">
      <Real unit="m/s" derivative="263"/>
    </ScalarVariable>
    <ScalarVariable name="der(rod.v)" valueReference="271" description="rate of change of rod.v" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="264"/>
    </ScalarVariable>
    <ScalarVariable name="der(servo.state.int_pressure)" valueReference="272" description="rate of change of servo.state.int_pressure" causality="local" variability="continuous">
      <Real unit="Pa" derivative="265"/>
    </ScalarVariable>
    <ScalarVariable name="der(servo.state.int_speed)" valueReference="273" description="rate of change of servo.state.int_speed" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="266"/>
    </ScalarVariable>
    <ScalarVariable name="der(jack.friction_lugre.z)" valueReference="274" description="rate of change of jack.friction_lugre.z" causality="local" variability="continuous">
      <Real unit="m/s" derivative="267"/>
    </ScalarVariable>
    <ScalarVariable name="der(fluid.heating.T)" valueReference="275" description="rate of change of fluid.heating.T" causality="local" variability="continuous">
      <Real unit="K/s" derivative="259"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_supplied)" valueReference="276" description="rate of change of energy.E_supplied" causality="local" variability="continuous">
      <Real unit="W" derivative="48"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_regenerated)" valueReference="277" description="rate of change of energy.E_regenerated" causality="local" variability="continuous">
      <Real unit="W" derivative="49"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_delivered)" valueReference="278" description="rate of change of energy.E_delivered" causality="local" variability="continuous">
      <Real unit="W" derivative="50"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_assisted)" valueReference="279" description="rate of change of energy.E_assisted" causality="local" variability="continuous">
      <Real unit="W" derivative="51"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_loss)" valueReference="280" description="rate of change of energy.E_loss" causality="local" variability="continuous">
      <Real unit="W" derivative="52"/>
    </ScalarVariable>
    <ScalarVariable name="A.p_start" valueReference="281" description="initial absolute pressure of node A when a run restarts from a measured state; 0: none (p0 and the plant at rest decide)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="B.p_start" valueReference="282" description="initial absolute pressure of node B when a run restarts from a measured state; 0: none (p0 and the plant at rest decide)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="shaft.w_start" valueReference="283" description="initial speed of shaft when a run restarts from a measured state (0: at rest)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rod.v_start" valueReference="284" description="initial speed of rod when a run restarts from a measured state (0: at rest)" causality="parameter" variability="fixed">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3"/>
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
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="68"/>
      <Unknown index="72"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="80"/>
      <Unknown index="84"/>
      <Unknown index="87"/>
      <Unknown index="91"/>
      <Unknown index="98"/>
      <Unknown index="101"/>
      <Unknown index="106"/>
      <Unknown index="110"/>
      <Unknown index="113"/>
      <Unknown index="125"/>
      <Unknown index="147"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="173"/>
      <Unknown index="178"/>
      <Unknown index="182"/>
      <Unknown index="195"/>
      <Unknown index="207"/>
      <Unknown index="214"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
    </Outputs>
    <Derivatives>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="3"/>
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
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="68"/>
      <Unknown index="72"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="80"/>
      <Unknown index="84"/>
      <Unknown index="87"/>
      <Unknown index="91"/>
      <Unknown index="98"/>
      <Unknown index="101"/>
      <Unknown index="106"/>
      <Unknown index="110"/>
      <Unknown index="113"/>
      <Unknown index="125"/>
      <Unknown index="147"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="173"/>
      <Unknown index="178"/>
      <Unknown index="182"/>
      <Unknown index="195"/>
      <Unknown index="207"/>
      <Unknown index="214"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
