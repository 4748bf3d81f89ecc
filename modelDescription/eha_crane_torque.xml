<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="EHA test crane (torque-driven)" guid="{0a8ba98b-9f12-a013-eb71-7378190a6e92}" description="Electro-hydrostatic actuator of the energy-recovery test crane, driven by the motor torque through the shaft inertia (for an external speed controller), with a switchable effect library" generationTool="eha 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="8">
  <ModelExchange modelIdentifier="eha_crane_torque" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="eha_crane_torque" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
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
  <DefaultExperiment startTime="0.0" stopTime="20.0" tolerance="1e-6" stepSize="0.001"/>
  <VendorAnnotations>
    <Tool name="eha">
      <Annotations>
        <Effect name="cylinder_coulomb" switch="cylinder_coulomb.enabled" magnitude="cylinder_coulomb.F_c" fit="cylinder_coulomb.F_c"/>
        <Effect name="cylinder_stribeck" switch="cylinder_stribeck.enabled" magnitude="cylinder_stribeck.F_s" fit="cylinder_stribeck.F_s cylinder_stribeck.v_s"/>
        <Effect name="cylinder_pressure_friction" switch="cylinder_pressure_friction.enabled" magnitude="cylinder_pressure_friction.k_pf" fit="cylinder_pressure_friction.k_pf"/>
        <Effect name="cross_piston_leakage" switch="cross_piston_leakage.enabled" magnitude="cross_piston_leakage.K_i" fit="cross_piston_leakage.K_i"/>
        <Effect name="rod_seal_leakage" switch="rod_seal_leakage.enabled" magnitude="rod_seal_leakage.K_e" fit="rod_seal_leakage.K_e"/>
        <Effect name="pump_coulomb_torque" switch="pump_coulomb_torque.enabled" magnitude="pump_coulomb_torque.T_c" fit="pump_coulomb_torque.T_c"/>
        <Effect name="pump_pressure_torque" switch="pump_pressure_torque.enabled" magnitude="pump_pressure_torque.c_p" fit="pump_pressure_torque.c_p"/>
        <Effect name="entrained_air" switch="entrained_air.enabled" magnitude="entrained_air.X0" fit="entrained_air.X0"/>
        <Effect name="turbulent_pump_leakage" switch="turbulent_pump_leakage.enabled" magnitude="turbulent_pump_leakage.K_t" fit="turbulent_pump_leakage.K_t"/>
        <Effect name="speed_dependent_leakage" switch="speed_dependent_leakage.enabled" magnitude="speed_dependent_leakage.C2" fit="speed_dependent_leakage.C2"/>
        <Effect name="thermal_viscosity" switch="thermal_viscosity.enabled" magnitude="thermal_viscosity.inv_C" fit="thermal_viscosity.inv_C"/>
        <PlantParameter name="d_piston"/>
        <PlantParameter name="d_rod"/>
        <PlantParameter name="stroke"/>
        <PlantParameter name="V_A0"/>
        <PlantParameter name="V_B0"/>
        <PlantParameter name="mass"/>
        <PlantParameter name="b_visc"/>
        <PlantParameter name="k_end"/>
        <PlantParameter name="b_end"/>
        <PlantParameter name="x0"/>
        <PlantParameter name="D_A_rev"/>
        <PlantParameter name="D_B_rev"/>
        <PlantParameter name="K_leak_A"/>
        <PlantParameter name="K_leak_B"/>
        <PlantParameter name="B_pump"/>
        <PlantParameter name="beta"/>
        <PlantParameter name="V_acc"/>
        <PlantParameter name="p_pre"/>
        <PlantParameter name="n_poly"/>
        <PlantParameter name="p_R0"/>
        <PlantParameter name="cv_crack"/>
        <PlantParameter name="K_cv"/>
        <PlantParameter name="rv_set"/>
        <PlantParameter name="K_rv"/>
        <PlantParameter name="J_motor"/>
        <EnergyCounters switch="energy.enabled" outputs="energy.E_stored energy.eta_cycle energy.E_supplied energy.E_regenerated energy.E_delivered energy.E_assisted energy.E_loss"/>
      </Annotations>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="motor_torque" valueReference="0" description="motor torque on the shaft, + accelerates towards + speed" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="load_force" valueReference="1" description="external load force on the rod, + pushes the rod in (against extension)" causality="input" variability="continuous">
      <Real unit="N" start="0.0" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_rod" valueReference="2" description="rod position, 0 = fully retracted" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_rod" valueReference="3" description="rod velocity, + extending" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="p_A" valueReference="4" description="absolute pressure of chamber A (piston side) with its hose" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_B" valueReference="5" description="absolute pressure of chamber B (rod side) with its hose" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="p_R" valueReference="6" description="absolute pressure of the accumulator (reservoir)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="motor_speed" valueReference="7" description="shaft speed, + moves oil from the accumulator into chamber A" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="T_shaft" valueReference="8" description="torque taken from the shaft by the pumps and their friction" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.q" valueReference="9" description="net flow of pump A into chamber A (geometric minus leakage)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.q" valueReference="10" description="net flow of chamber B into pump B (geometric plus leakage)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.q_leak" valueReference="11" description="total leakage of pump A to the accumulator" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.q_leak" valueReference="12" description="total leakage of pump B to the accumulator" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="check_valve_A.q" valueReference="13" description="flow through the check valve from the accumulator into A" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="check_valve_B.q" valueReference="14" description="flow through the check valve from the accumulator into B" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_valve_A.q" valueReference="15" description="flow through the relief valve from A to the accumulator" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_valve_B.q" valueReference="16" description="flow through the relief valve from B to the accumulator" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="accumulator.V_oil" valueReference="17" description="oil volume in the accumulator" causality="output" variability="continuous">
      <Real unit="m3"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.F_friction" valueReference="18" description="total friction force on the rod (viscous and effects), opposing extension" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.F_end" valueReference="19" description="end-stop force on the rod, + extending" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="P_loss" valueReference="20" description="power dissipated in the oil: leakage and valve flows through their pressure drops, rod and shaft friction" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="P_shaft" valueReference="21" description="mechanical power the motor gives the shaft, torque times speed (negative: regenerating)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="P_hydraulic" valueReference="22" description="hydraulic power of the pumps, their net flows times their pressure rises (negative: they motor)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="P_cylinder" valueReference="23" description="power of the chamber pressures on the piston (counted from the atmosphere), pressure force times rod velocity" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="P_load" valueReference="24" description="power the rod gives the external load, load_force v (negative: the load drives the rod)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.P_loss" valueReference="25" description="power lost in pump A: its leakage flow through its pressure rise" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.P_loss" valueReference="26" description="power lost in pump B: its leakage flow through its pressure rise" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="shaft.P_loss" valueReference="27" description="power lost to the pumps&apos; friction torques on the shaft (viscous and effects)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="check_valve_A.P_loss" valueReference="28" description="power lost throttling in check valve A" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="check_valve_B.P_loss" valueReference="29" description="power lost throttling in check valve B" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="relief_valve_A.P_loss" valueReference="30" description="power lost throttling in relief valve A" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="relief_valve_B.P_loss" valueReference="31" description="power lost throttling in relief valve B" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.P_loss" valueReference="32" description="power lost in the cylinder: rod friction (viscous and effects), leakage across the piston and past the rod seal" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="end_stops.P_loss" valueReference="33" description="power the end stops&apos; damping dissipates (in the stops, not in the oil)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.enabled" valueReference="34" description="integrates the energy counters energy.E_* (and so E_stored and eta_cycle), at about 9 % of the run time; the powers and losses are outputs either way" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="energy.P_supplied" valueReference="35" description="power the drives supply (negative: regenerating)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.P_delivered" valueReference="36" description="power delivered to external loads (negative: the loads drive)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.P_loss" valueReference="37" description="power dissipated in all components" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_stored" valueReference="38" description="energy stored since the start (kinetic, height, gas, oil): supplied - regenerated - delivered + assisted - loss (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.eta_cycle" valueReference="39" description="cycle efficiency: (E_delivered + E_regenerated) / (E_supplied + E_assisted), useful out over in for resistive and assistive phases (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_supplied" valueReference="40" description="energy the drives supplied while motoring (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_regenerated" valueReference="41" description="energy the drives took back while regenerating (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_delivered" valueReference="42" description="energy delivered to external loads (resistive phases) (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_assisted" valueReference="43" description="energy external loads gave to the plant (assistive phases) (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_loss" valueReference="44" description="energy dissipated in the components (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="d_piston" valueReference="45" description="piston diameter" causality="parameter" variability="fixed">
      <Real unit="m" start="0.06" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_rod" valueReference="46" description="rod diameter" causality="parameter" variability="fixed">
      <Real unit="m" start="0.03" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="stroke" valueReference="47" description="cylinder stroke" causality="parameter" variability="fixed">
      <Real unit="m" start="0.4" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_A0" valueReference="48" description="dead volume of chamber A with its hose" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.0002" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_B0" valueReference="49" description="dead volume of chamber B with its hose" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.0002" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="mass" valueReference="50" description="moving mass of rod, piston and load" causality="parameter" variability="fixed">
      <Real unit="kg" start="100.0" min="0.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="b_visc" valueReference="51" description="viscous friction coefficient of the cylinder" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="3000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="k_end" valueReference="52" description="end-stop stiffness" causality="parameter" variability="fixed">
      <Real unit="N/m" start="100000000.0" min="0.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="b_end" valueReference="53" description="end-stop damping" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="20000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="54" description="initial rod position (0 = fully retracted)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.1" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_A_rev" valueReference="55" description="displacement of pump A per revolution" causality="parameter" variability="fixed">
      <Real unit="m3/rev" start="1.303e-5" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="D_B_rev" valueReference="56" description="displacement of pump B per revolution" causality="parameter" variability="fixed">
      <Real unit="m3/rev" start="9.35e-6" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="K_leak_A" valueReference="57" description="laminar leakage coefficient of pump A" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="1e-12" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="K_leak_B" valueReference="58" description="laminar leakage coefficient of pump B" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="1e-12" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="B_pump" valueReference="59" description="viscous torque coefficient of the pump shaft" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.001" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="beta" valueReference="60" description="effective bulk modulus of the oil" causality="parameter" variability="fixed">
      <Real unit="Pa" start="800000000.0" min="10000000.0" max="10000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_acc" valueReference="61" description="accumulator gas volume at precharge" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.0007" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_pre" valueReference="62" description="accumulator precharge pressure (absolute)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="400000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="n_poly" valueReference="63" description="polytropic exponent of the accumulator gas" causality="parameter" variability="fixed">
      <Real unit="1" start="1.4" min="1.0" max="1.67"/>
    </ScalarVariable>
    <ScalarVariable name="p_R0" valueReference="64" description="initial accumulator pressure (absolute)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="600000.0" min="1000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cv_crack" valueReference="65" description="cracking pressure of the check valves" causality="parameter" variability="fixed">
      <Real unit="Pa" start="250000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_cv" valueReference="66" description="flow gain of the check valves above cracking" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="rv_set" valueReference="67" description="relief valve setting above the accumulator pressure" causality="parameter" variability="fixed">
      <Real unit="Pa" start="3000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_rv" valueReference="68" description="flow gain of the relief valves above the setting" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="J_motor" valueReference="69" description="inertia of motor and pump shaft (torque-driven variant)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.002" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_coulomb.enabled" valueReference="70" description="switches on the effect: Coulomb friction of the cylinder seals" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_coulomb.F_c" valueReference="71" description="Coulomb friction force of the cylinder" causality="parameter" variability="tunable">
      <Real unit="N" start="300.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_coulomb.v_c" valueReference="72" description="velocity that smooths the sign of the Coulomb force" causality="parameter" variability="tunable">
      <Real unit="m/s" start="0.001" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_coulomb.F" valueReference="73" description="Coulomb friction force on the rod, opposing extension (the effect&apos;s own contribution; neutral when it is off)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_stribeck.enabled" valueReference="74" description="switches on the effect: Stribeck (breakaway) friction of the cylinder" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_stribeck.F_s" valueReference="75" description="Stribeck (breakaway) excess force of the cylinder" causality="parameter" variability="tunable">
      <Real unit="N" start="200.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_stribeck.v_s" valueReference="76" description="Stribeck velocity, over which the excess decays" causality="parameter" variability="tunable">
      <Real unit="m/s" start="0.005" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_stribeck.v_c" valueReference="77" description="velocity that smooths the sign of the Stribeck force" causality="parameter" variability="tunable">
      <Real unit="m/s" start="0.001" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_stribeck.F" valueReference="78" description="Stribeck friction force on the rod, opposing extension (the effect&apos;s own contribution; neutral when it is off)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_pressure_friction.enabled" valueReference="79" description="switches on the effect: seal friction proportional to the chamber pressures" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_pressure_friction.k_pf" valueReference="80" description="friction force per pascal of gauge chamber pressure" causality="parameter" variability="tunable">
      <Real unit="N/Pa" start="0.0001" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_pressure_friction.v_c" valueReference="81" description="velocity that smooths the sign of the force" causality="parameter" variability="tunable">
      <Real unit="m/s" start="0.001" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_pressure_friction.F" valueReference="82" description="pressure-dependent seal friction on the rod, opposing extension (the effect&apos;s own contribution; neutral when it is off)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cross_piston_leakage.enabled" valueReference="83" description="switches on the effect: internal leakage across the piston" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="cross_piston_leakage.K_i" valueReference="84" description="laminar leakage coefficient across the piston" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="2e-12" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="cross_piston_leakage.q" valueReference="85" description="leakage flow across the piston, A to B (the effect&apos;s own contribution; neutral when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="rod_seal_leakage.enabled" valueReference="86" description="switches on the effect: external leakage past the rod seal" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="rod_seal_leakage.K_e" valueReference="87" description="laminar leakage coefficient of the rod seal" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="5e-13" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="rod_seal_leakage.q" valueReference="88" description="oil lost past the rod seal from chamber B (the effect&apos;s own contribution; neutral when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_coulomb_torque.enabled" valueReference="89" description="switches on the effect: Coulomb friction torque of the pumps" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_coulomb_torque.T_c" valueReference="90" description="Coulomb friction torque of the pump shaft" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.3" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_coulomb_torque.w_c" valueReference="91" description="speed that smooths the sign of the torque" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_coulomb_torque.T" valueReference="92" description="Coulomb friction torque taken from the shaft (the effect&apos;s own contribution; neutral when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_pressure_torque.enabled" valueReference="93" description="switches on the effect: pump friction torque proportional to the pressure load" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump_pressure_torque.c_p" valueReference="94" description="friction torque as a fraction of the ideal pump torques" causality="parameter" variability="tunable">
      <Real unit="1" start="0.05" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_pressure_torque.w_c" valueReference="95" description="speed that smooths the sign of the torque" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_pressure_torque.T" valueReference="96" description="pressure-dependent friction torque taken from the shaft (the effect&apos;s own contribution; neutral when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="entrained_air.enabled" valueReference="97" description="switches on the effect: entrained air in the oil (Nykanen bulk modulus)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="entrained_air.X0" valueReference="98" description="volume fraction of free air at atmospheric pressure" causality="parameter" variability="tunable">
      <Real unit="1" start="0.02" min="0.0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="entrained_air.beta_A" valueReference="99" description="effective bulk modulus in chamber A (the effect&apos;s own contribution; neutral when it is off)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="entrained_air.beta_B" valueReference="100" description="effective bulk modulus in chamber B (the effect&apos;s own contribution; neutral when it is off)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="turbulent_pump_leakage.enabled" valueReference="101" description="switches on the effect: turbulent (square-root) leakage of the pumps" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="turbulent_pump_leakage.K_t" valueReference="102" description="turbulent leakage coefficient of each pump" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa0.5)" start="1.5e-9" min="0.0" max="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="turbulent_pump_leakage.q_A" valueReference="103" description="turbulent leakage of pump A to the reservoir (the effect&apos;s own contribution; neutral when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="turbulent_pump_leakage.q_B" valueReference="104" description="turbulent leakage of pump B to the reservoir (the effect&apos;s own contribution; neutral when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="speed_dependent_leakage.enabled" valueReference="105" description="switches on the effect: pump leakage growing with shaft speed" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="speed_dependent_leakage.C2" valueReference="106" description="leakage coefficient per unit of shaft speed" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa.rad/s)" start="5e-15" min="0.0" max="1e-9"/>
    </ScalarVariable>
    <ScalarVariable name="speed_dependent_leakage.q_A" valueReference="107" description="speed-dependent leakage of pump A to the reservoir (the effect&apos;s own contribution; neutral when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="speed_dependent_leakage.q_B" valueReference="108" description="speed-dependent leakage of pump B to the reservoir (the effect&apos;s own contribution; neutral when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="thermal_viscosity.enabled" valueReference="109" description="switches on the effect: oil heated by the losses thins (ASTM D341): more leakage, less viscous friction" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="thermal_viscosity.inv_C" valueReference="110" description="inverse heat capacity 1/C of the oil and the parts it heats (0: the oil keeps T0)" causality="parameter" variability="tunable">
      <Real unit="K/J" start="0.005" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="thermal_viscosity.R_th" valueReference="111" description="thermal resistance from the oil to the surroundings" causality="parameter" variability="tunable">
      <Real unit="K/W" start="1.0" min="0.0001" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="thermal_viscosity.T_sur" valueReference="112" description="temperature of the surroundings" causality="parameter" variability="tunable">
      <Real unit="K" start="313.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="thermal_viscosity.T0" valueReference="113" description="initial oil temperature, at which the plant&apos;s leakage and viscous friction coefficients hold" causality="parameter" variability="tunable">
      <Real unit="K" start="313.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="thermal_viscosity.nu_40" valueReference="114" description="kinematic viscosity of the oil at 40 degC (datasheet)" causality="parameter" variability="tunable">
      <Real unit="m2/s" start="4.6e-5" min="1e-6" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="thermal_viscosity.nu_100" valueReference="115" description="kinematic viscosity of the oil at 100 degC (datasheet)" causality="parameter" variability="tunable">
      <Real unit="m2/s" start="6.8e-6" min="1e-6" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="thermal_viscosity.q_A" valueReference="116" description="change of the laminar leakage of pump A with the oil&apos;s viscosity (the effect&apos;s own contribution; neutral when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="thermal_viscosity.q_B" valueReference="117" description="change of the laminar leakage of pump B with the oil&apos;s viscosity (the effect&apos;s own contribution; neutral when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="thermal_viscosity.F" valueReference="118" description="change of the cylinder&apos;s viscous friction with the oil&apos;s viscosity, opposing extension (the effect&apos;s own contribution; neutral when it is off)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thermal_viscosity.T_visc" valueReference="119" description="change of the shaft&apos;s viscous torque with the oil&apos;s viscosity (the effect&apos;s own contribution; neutral when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="thermal_viscosity.T_oil" valueReference="120" description="oil temperature (the effect&apos;s state; its initial value when the effect is off)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="solver.rtol" valueReference="121" description="relative tolerance of the embedded integrator, used unless fmi2SetupExperiment defines one" causality="parameter" variability="fixed">
      <Real unit="1" start="1e-6" min="1e-12" max="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_A)" valueReference="122" description="rate of change of p_A" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="5"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_B)" valueReference="123" description="rate of change of p_B" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="6"/>
    </ScalarVariable>
    <ScalarVariable name="der(motor_speed)" valueReference="124" description="rate of change of motor_speed" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="8"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_rod)" valueReference="125" description="rate of change of x_rod" causality="local" variability="continuous">
      <Real unit="m/s" derivative="3"/>
    </ScalarVariable>
    <ScalarVariable name="der(v_rod)" valueReference="126" description="rate of change of v_rod" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="4"/>
    </ScalarVariable>
    <ScalarVariable name="der(accumulator.V_oil)" valueReference="127" description="rate of change of accumulator.V_oil" causality="local" variability="continuous">
      <Real unit="m3/s" derivative="18"/>
    </ScalarVariable>
    <ScalarVariable name="der(thermal_viscosity.T_oil)" valueReference="128" description="rate of change of thermal_viscosity.T_oil" causality="local" variability="continuous">
      <Real unit="K/s" derivative="121"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_supplied)" valueReference="129" description="rate of change of energy.E_supplied" causality="local" variability="continuous">
      <Real unit="W" derivative="41"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_regenerated)" valueReference="130" description="rate of change of energy.E_regenerated" causality="local" variability="continuous">
      <Real unit="W" derivative="42"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_delivered)" valueReference="131" description="rate of change of energy.E_delivered" causality="local" variability="continuous">
      <Real unit="W" derivative="43"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_assisted)" valueReference="132" description="rate of change of energy.E_assisted" causality="local" variability="continuous">
      <Real unit="W" derivative="44"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_loss)" valueReference="133" description="rate of change of energy.E_loss" causality="local" variability="continuous">
      <Real unit="W" derivative="45"/>
    </ScalarVariable>
    <ScalarVariable name="A.p_start" valueReference="134" description="initial absolute pressure of node A when a run restarts from a measured state; 0: none (p0 and the plant at rest decide)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="B.p_start" valueReference="135" description="initial absolute pressure of node B when a run restarts from a measured state; 0: none (p0 and the plant at rest decide)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.shaft.w_start" valueReference="136" description="initial speed of drive.shaft when a run restarts from a measured state (0: at rest)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.rod.v_start" valueReference="137" description="initial speed of cylinder.rod when a run restarts from a measured state (0: at rest)" causality="parameter" variability="fixed">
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
      <Unknown index="74"/>
      <Unknown index="79"/>
      <Unknown index="83"/>
      <Unknown index="86"/>
      <Unknown index="89"/>
      <Unknown index="93"/>
      <Unknown index="97"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
    </Outputs>
    <Derivatives>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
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
      <Unknown index="74"/>
      <Unknown index="79"/>
      <Unknown index="83"/>
      <Unknown index="86"/>
      <Unknown index="89"/>
      <Unknown index="93"/>
      <Unknown index="97"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
