<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="loader_lift" guid="{5537b059-9706-336f-857e-622f972e3d76}" description="Wheel-loader lift EHA: PMSM drive with cascade control, 50.7 cm3/rev pump, pilot-operated check valves, load-holding valves, 6 l accumulator, 100.5/68.7 cm2 x 640 mm cylinder" generationTool="eha 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="25">
  <ModelExchange modelIdentifier="loader_lift" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="loader_lift" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="A.s">
      <BaseUnit s="1" A="1"/>
    </Unit>
    <Unit name="A.s/rad">
      <BaseUnit s="1" A="1" rad="-1"/>
    </Unit>
    <Unit name="A/rad">
      <BaseUnit A="1" rad="-1"/>
    </Unit>
    <Unit name="A/s">
      <BaseUnit s="-1" A="1"/>
    </Unit>
    <Unit name="H">
      <BaseUnit kg="1" m="2" s="-2" A="-2"/>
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
    <Unit name="Ohm">
      <BaseUnit kg="1" m="2" s="-3" A="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="Pa/s">
      <BaseUnit kg="1" m="-1" s="-3"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="V/(A.s)">
      <BaseUnit kg="1" m="2" s="-4" A="-2"/>
    </Unit>
    <Unit name="V/A">
      <BaseUnit kg="1" m="2" s="-3" A="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="Wb">
      <BaseUnit kg="1" m="2" s="-2" A="-1"/>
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
    <Unit name="m/(s.Pa)">
      <BaseUnit kg="-1" m="2" s="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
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
        <Effect name="cylinder.friction_viscous" switch="cylinder.friction_viscous.enabled" magnitude="cylinder.friction_viscous.b" fit="cylinder.friction_viscous.b"/>
        <Effect name="cylinder.leak_internal" switch="cylinder.leak_internal.enabled" magnitude="cylinder.leak_internal.K" fit="cylinder.leak_internal.K"/>
        <Effect name="cylinder.leak_rod_seal" switch="cylinder.leak_rod_seal.enabled" magnitude="cylinder.leak_rod_seal.K" fit="cylinder.leak_rod_seal.K"/>
        <Effect name="cylinder.friction_coulomb" switch="cylinder.friction_coulomb.enabled" magnitude="cylinder.friction_coulomb.F_c" fit="cylinder.friction_coulomb.F_c"/>
        <Effect name="cylinder.friction_stribeck" switch="cylinder.friction_stribeck.enabled" magnitude="cylinder.friction_stribeck.F_s" fit="cylinder.friction_stribeck.F_s cylinder.friction_stribeck.v_s"/>
        <Effect name="cylinder.friction_pressure" switch="cylinder.friction_pressure.enabled" magnitude="cylinder.friction_pressure.k_pf" fit="cylinder.friction_pressure.k_pf"/>
        <Effect name="cylinder.friction_table" switch="cylinder.friction_table.enabled" magnitude="cylinder.friction_table.F_0" fit="cylinder.friction_table.F_0 cylinder.friction_table.s0 cylinder.friction_table.s1 cylinder.friction_table.s2 cylinder.friction_table.s3 cylinder.friction_table.s4 cylinder.friction_table.s5 cylinder.friction_table.s6 cylinder.friction_table.s7"/>
        <Effect name="cylinder.leak_table" switch="cylinder.leak_table.enabled" magnitude="cylinder.leak_table.K" fit="cylinder.leak_table.K cylinder.leak_table.s0 cylinder.leak_table.s1 cylinder.leak_table.s2 cylinder.leak_table.s3 cylinder.leak_table.s4 cylinder.leak_table.s5 cylinder.leak_table.s6 cylinder.leak_table.s7"/>
        <Effect name="cylinder.friction_lugre" switch="cylinder.friction_lugre.enabled" magnitude="cylinder.friction_lugre.F_c" fit="cylinder.friction_lugre.F_c cylinder.friction_lugre.r_s"/>
        <Effect name="lhv_A.leak_laminar" switch="lhv_A.leak_laminar.enabled" magnitude="lhv_A.leak_laminar.K" fit="lhv_A.leak_laminar.K"/>
        <Effect name="lhv_B.leak_laminar" switch="lhv_B.leak_laminar.enabled" magnitude="lhv_B.leak_laminar.K" fit="lhv_B.leak_laminar.K"/>
        <Effect name="pocv_A.leak_laminar" switch="pocv_A.leak_laminar.enabled" magnitude="pocv_A.leak_laminar.K" fit="pocv_A.leak_laminar.K"/>
        <Effect name="pocv_B.leak_laminar" switch="pocv_B.leak_laminar.enabled" magnitude="pocv_B.leak_laminar.K" fit="pocv_B.leak_laminar.K"/>
        <Effect name="relief_A.leak_laminar" switch="relief_A.leak_laminar.enabled" magnitude="relief_A.leak_laminar.K" fit="relief_A.leak_laminar.K"/>
        <Effect name="relief_B.leak_laminar" switch="relief_B.leak_laminar.enabled" magnitude="relief_B.leak_laminar.K" fit="relief_B.leak_laminar.K"/>
        <Effect name="fluid.entrained_air" switch="fluid.entrained_air.enabled" magnitude="fluid.entrained_air.X0" fit="fluid.entrained_air.X0"/>
        <Effect name="fluid.heating" switch="fluid.heating.enabled" magnitude="fluid.heating.inv_C" fit="fluid.heating.inv_C"/>
        <PlantParameter name="drive.R_s"/>
        <PlantParameter name="drive.L_s"/>
        <PlantParameter name="drive.pole_pairs"/>
        <PlantParameter name="drive.psi"/>
        <PlantParameter name="drive.J"/>
        <PlantParameter name="drive.K_pc"/>
        <PlantParameter name="drive.K_ic"/>
        <PlantParameter name="drive.K_ps"/>
        <PlantParameter name="drive.K_is"/>
        <PlantParameter name="drive.U_dc"/>
        <PlantParameter name="drive.eta_inv"/>
        <PlantParameter name="drive.i_max"/>
        <PlantParameter name="drive.m_Fe"/>
        <PlantParameter name="drive.eps_Fe"/>
        <PlantParameter name="drive.K_p"/>
        <PlantParameter name="drive.K_ff"/>
        <PlantParameter name="drive.w_pf"/>
        <PlantParameter name="drive.K_pf"/>
        <PlantParameter name="drive.D_pump"/>
        <PlantParameter name="drive.A_a"/>
        <PlantParameter name="drive.A_b"/>
        <PlantParameter name="drive.p_load0"/>
        <PlantParameter name="drive.T0"/>
        <PlantParameter name="pump.D"/>
        <PlantParameter name="cylinder.d_piston"/>
        <PlantParameter name="cylinder.d_rod"/>
        <PlantParameter name="cylinder.stroke"/>
        <PlantParameter name="cylinder.V_a0"/>
        <PlantParameter name="cylinder.V_b0"/>
        <PlantParameter name="cylinder.mass"/>
        <PlantParameter name="cylinder.x0"/>
        <PlantParameter name="cylinder.d_rod_a"/>
        <PlantParameter name="lhv_A.area"/>
        <PlantParameter name="lhv_B.area"/>
        <PlantParameter name="pocv_A.area"/>
        <PlantParameter name="pocv_B.area"/>
        <PlantParameter name="relief_A.p_set"/>
        <PlantParameter name="relief_A.gain"/>
        <PlantParameter name="relief_B.p_set"/>
        <PlantParameter name="relief_B.gain"/>
        <PlantParameter name="accumulator.V_gas"/>
        <PlantParameter name="accumulator.p_pre"/>
        <PlantParameter name="accumulator.n"/>
        <PlantParameter name="accumulator.margin"/>
        <PlantParameter name="fluid.beta_oil"/>
        <PlantParameter name="fluid.density"/>
        <PlantParameter name="fluid.temperature"/>
        <EnergyCounters switch="energy.enabled" outputs="energy.E_stored energy.eta_cycle energy.E_supplied energy.E_regenerated energy.E_delivered energy.E_assisted energy.E_loss"/>
      </Annotations>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="drive.x_ref" valueReference="0" description="rod position set point (control = position)" causality="input" variability="continuous">
      <Real unit="m" start="0.2" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.v_ref" valueReference="1" description="rod velocity feedforward (control = position)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.lhv_command" valueReference="2" description="the open command (&gt; 0.5) the load-holding valves get (control = position): while they are closed by their rule the speed set point is 0" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.load_force" valueReference="3" description="external load on the rod, + opposing extension" causality="input" variability="continuous">
      <Real unit="N" start="50000.0" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="lhv_A.command" valueReference="4" description="open command (&gt; 0.5: open)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="lhv_A.x_ref" valueReference="5" description="position set point (rule = command_or_error)" causality="input" variability="continuous">
      <Real unit="m" start="0.2" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="lhv_B.command" valueReference="6" description="open command (&gt; 0.5: open)" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="lhv_B.x_ref" valueReference="7" description="position set point (rule = command_or_error)" causality="input" variability="continuous">
      <Real unit="m" start="0.2" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="A.p" valueReference="8" description="absolute pressure of node A" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="B.p" valueReference="9" description="absolute pressure of node B" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="PA.p" valueReference="10" description="absolute pressure of node PA" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="PB.p" valueReference="11" description="absolute pressure of node PB" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="ACC.p" valueReference="12" description="absolute pressure of node ACC" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="A.beta" valueReference="13" description="effective bulk modulus of the oil at node A (with entrained air, if on)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="B.beta" valueReference="14" description="effective bulk modulus of the oil at node B (with entrained air, if on)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="PA.beta" valueReference="15" description="effective bulk modulus of the oil at node PA (with entrained air, if on)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="PB.beta" valueReference="16" description="effective bulk modulus of the oil at node PB (with entrained air, if on)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="ACC.beta" valueReference="17" description="effective bulk modulus of the oil at node ACC (with entrained air, if on)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="drive.torque" valueReference="18" description="electromagnetic torque (drive)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="drive.speed" valueReference="19" description="shaft speed (drive)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="drive.i_d" valueReference="20" description="d-axis current (drive)" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="drive.i_q" valueReference="21" description="q-axis current (drive)" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="drive.P_el" valueReference="22" description="electrical power at the machine terminals (drive)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="drive.P_dc" valueReference="23" description="power drawn from the DC link (negative: regenerating) (drive)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="drive.P_copper" valueReference="24" description="copper loss 3/2 R_s (i_d^2 + i_q^2) (drive)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="drive.P_iron" valueReference="25" description="iron loss K_Fe m eps |p w|^1.5 / (1000 pi^1.5) (drive)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="drive.P_inverter" valueReference="26" description="inverter loss (drive)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="drive.speed_set" valueReference="27" description="speed set point of the speed loop (drive)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="drive.P_loss" valueReference="28" description="power dissipated in drive" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump.q" valueReference="29" description="net flow from a to b (geometric flow minus leakage) (pump)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.q_leak" valueReference="30" description="total leakage from b back to a (pump)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque" valueReference="31" description="torque the unit takes from its shaft (negative when it drives the shaft) (pump)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.speed" valueReference="32" description="shaft speed (pump)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.P_hyd" valueReference="33" description="hydraulic power q (p_b - p_a) delivered (pump)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump.P_shaft" valueReference="34" description="mechanical power torque * speed taken from the shaft (pump)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump.P_leak" valueReference="35" description="power lost to leakage, q_leak (p_b - p_a) (pump)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump.P_friction" valueReference="36" description="power lost to the friction torques, their sum times the speed (pump)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump.dp" valueReference="37" description="pressure rise p_b - p_a across the unit (its load) (pump)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pump.P_loss" valueReference="38" description="power dissipated in pump" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.x" valueReference="39" description="rod position from the retracted stop (cylinder)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.v" valueReference="40" description="rod velocity, + extending (cylinder)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.F_pressure" valueReference="41" description="pressure force on the piston, + extending (cylinder)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.F_friction" valueReference="42" description="friction force of the enabled terms, + opposing extension (cylinder)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.F_end" valueReference="43" description="end-stop force, + extending (cylinder)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.P_cylinder" valueReference="44" description="power of the chamber pressures on the piston, F_pressure v (cylinder)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.P_loss" valueReference="45" description="power dissipated in cylinder" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="lhv_A.q" valueReference="46" description="flow from a to b (lhv_A)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="lhv_A.opening" valueReference="47" description="opening, 0 .. 1 (lhv_A)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="lhv_A.dp" valueReference="48" description="pressure difference a - b it holds (lhv_A)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="lhv_A.P_loss" valueReference="49" description="power dissipated in lhv_A" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="lhv_B.q" valueReference="50" description="flow from a to b (lhv_B)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="lhv_B.opening" valueReference="51" description="opening, 0 .. 1 (lhv_B)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="lhv_B.dp" valueReference="52" description="pressure difference a - b it holds (lhv_B)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="lhv_B.P_loss" valueReference="53" description="power dissipated in lhv_B" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pocv_A.q" valueReference="54" description="flow from a to b (pocv_A)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pocv_A.opening" valueReference="55" description="opening, 0 .. 1 (pocv_A)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="pocv_A.P_loss" valueReference="56" description="power dissipated in pocv_A" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pocv_B.q" valueReference="57" description="flow from a to b (pocv_B)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pocv_B.opening" valueReference="58" description="opening, 0 .. 1 (pocv_B)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="pocv_B.P_loss" valueReference="59" description="power dissipated in pocv_B" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.q" valueReference="60" description="flow from a to b (relief_A)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.P_loss" valueReference="61" description="power dissipated in relief_A" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.q" valueReference="62" description="flow from a to b (relief_B)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.P_loss" valueReference="63" description="power dissipated in relief_B" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="accumulator.V_oil" valueReference="64" description="oil volume inside (accumulator)" causality="output" variability="continuous">
      <Real unit="m3"/>
    </ScalarVariable>
    <ScalarVariable name="accumulator.p" valueReference="65" description="oil (and gas) pressure (accumulator)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="accumulator.P_loss" valueReference="66" description="power dissipated in accumulator" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.enabled" valueReference="67" description="integrates the energy counters energy.E_* (and so E_stored and eta_cycle); the powers and losses are outputs either way" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="energy.P_supplied" valueReference="68" description="power the drives supply (negative: regenerating)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.P_delivered" valueReference="69" description="power delivered to external loads (negative: the loads drive)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.P_loss" valueReference="70" description="power dissipated in all components" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_stored" valueReference="71" description="energy stored since the start (kinetic, height, gas, oil): supplied - regenerated - delivered + assisted - loss (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.eta_cycle" valueReference="72" description="cycle efficiency: (E_delivered + E_regenerated) / (E_supplied + E_assisted), useful out over in for resistive and assistive phases (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_supplied" valueReference="73" description="energy the drives supplied while motoring (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_regenerated" valueReference="74" description="energy the drives took back while regenerating (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_delivered" valueReference="75" description="energy delivered to external loads (resistive phases) (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_assisted" valueReference="76" description="energy external loads gave to the plant (assistive phases) (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_loss" valueReference="77" description="energy dissipated in the components (0 unless energy.enabled)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="drive.R_s" valueReference="78" description="stator phase resistance" causality="parameter" variability="fixed">
      <Real unit="Ohm" start="0.08435211983870454" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.L_s" valueReference="79" description="stator inductance (surface magnets, L_d = L_q)" causality="parameter" variability="fixed">
      <Real unit="H" start="0.002506690353697352" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.pole_pairs" valueReference="80" description="pole pairs" causality="parameter" variability="fixed">
      <Real unit="1" start="3.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.psi" valueReference="81" description="magnet flux linkage (peak)" causality="parameter" variability="fixed">
      <Real unit="Wb" start="0.08573547202779162" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.J" valueReference="82" description="rotor inertia J_PM" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0035" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.K_pc" valueReference="83" description="current loop proportional gain" causality="parameter" variability="fixed">
      <Real unit="V/A" start="3.15" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.K_ic" valueReference="84" description="current loop integral gain" causality="parameter" variability="fixed">
      <Real unit="V/(A.s)" start="106.0" min="0.0" max="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.K_ps" valueReference="85" description="speed loop proportional gain" causality="parameter" variability="fixed">
      <Real unit="A.s/rad" start="2.28" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.K_is" valueReference="86" description="speed loop integral gain" causality="parameter" variability="fixed">
      <Real unit="A/rad" start="115.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.U_dc" valueReference="87" description="DC-link voltage" causality="parameter" variability="fixed">
      <Real unit="V" start="650.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.eta_inv" valueReference="88" description="inverter efficiency, one way motoring, the other regenerating" causality="parameter" variability="fixed">
      <Real unit="1" start="0.97" min="0.5" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.i_max" valueReference="89" description="current limit" causality="parameter" variability="fixed">
      <Real unit="A" start="300.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.m_Fe" valueReference="90" description="machine mass in the iron-loss law" causality="parameter" variability="fixed">
      <Real unit="kg" start="25.0" min="0.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.eps_Fe" valueReference="91" description="iron fraction of that mass" causality="parameter" variability="fixed">
      <Real unit="1" start="0.5" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.K_p" valueReference="92" description="position loop gain" causality="parameter" variability="fixed">
      <Real unit="1/s" start="2.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.K_ff" valueReference="93" description="velocity feedforward gain" causality="parameter" variability="fixed">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.w_pf" valueReference="94" description="corner of the high-pass load-pressure feedback" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="6.6" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.K_pf" valueReference="95" description="load-pressure feedback gain (1.5e-4 m/(s bar))" causality="parameter" variability="fixed">
      <Real unit="m/(s.Pa)" start="1.5e-9" min="0.0" max="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="drive.D_pump" valueReference="96" description="pump displacement (rod velocity to motor speed)" causality="parameter" variability="fixed">
      <Real unit="m3/rev" start="5.07e-5" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="drive.A_a" valueReference="97" description="piston area (rod velocity to motor speed, load pressure)" causality="parameter" variability="fixed">
      <Real unit="m2" start="0.01005" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.A_b" valueReference="98" description="annulus area (load pressure)" causality="parameter" variability="fixed">
      <Real unit="m2" start="0.00687" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.p_load0" valueReference="99" description="initial state of the pressure filter: the load pressure at the start" causality="parameter" variability="fixed">
      <Real unit="Pa" start="4975124.4" min="-100000000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive.T0" valueReference="100" description="torque the loops hold at the start (their integrators preset to it)" causality="parameter" variability="fixed">
      <Real unit="N.m" start="36.571" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.D" valueReference="101" description="geometric displacement per revolution" causality="parameter" variability="fixed">
      <Real unit="m3/rev" start="5.07e-5" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar.enabled" valueReference="102" description="switches on the effect of pump: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar.K" valueReference="103" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="1e-12" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar.q" valueReference="104" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar.q_visc" valueReference="105" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar_mu.enabled" valueReference="106" description="switches on the effect of pump: laminar leakage K_mu dp / mu, growing as the oil thins with temperature" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar_mu.K_mu" valueReference="107" description="leakage coefficient times the dynamic viscosity" causality="parameter" variability="tunable">
      <Real unit="m3" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar_mu.q" valueReference="108" description="laminar leakage K_mu dp / mu, growing as the oil thins with temperature (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_turbulent.enabled" valueReference="109" description="switches on the effect of pump: turbulent (square-root) leakage K_t dp / sqrt(|dp| + dp_s) across the unit" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_turbulent.K_t" valueReference="110" description="turbulent leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa0.5)" start="0.0" min="0.0" max="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_turbulent.dp_s" valueReference="111" description="pressure below which the square root becomes linear" causality="parameter" variability="tunable">
      <Real unit="Pa" start="10000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_turbulent.q" valueReference="112" description="turbulent (square-root) leakage K_t dp / sqrt(|dp| + dp_s) across the unit (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_speed.enabled" valueReference="113" description="switches on the effect of pump: speed-dependent leakage C |w| dp across the unit" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_speed.C" valueReference="114" description="leakage coefficient per unit of shaft speed" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa.rad/s)" start="0.0" min="0.0" max="1e-9"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_speed.q" valueReference="115" description="speed-dependent leakage C |w| dp across the unit (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_regression.enabled" valueReference="116" description="switches on the effect of pump: the thesis&apos;s regression alpha0 + beta1 |dp| + beta2 sqrt|dp| + beta3 ln T, clipped at 0, from the high port to the low one" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_regression.alpha0" valueReference="117" description="intercept" causality="parameter" variability="tunable">
      <Real unit="m3/s" start="0.0" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_regression.beta1" valueReference="118" description="coefficient of |dp|" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="-1e-6" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_regression.beta2" valueReference="119" description="coefficient of sqrt(|dp|)" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa0.5)" start="0.0" min="-0.001" max="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_regression.beta3" valueReference="120" description="coefficient of ln(T / 1 K)" causality="parameter" variability="tunable">
      <Real unit="m3/s" start="0.0" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_regression.dp_s" valueReference="121" description="pressure over which the leakage changes direction" causality="parameter" variability="tunable">
      <Real unit="Pa" start="10000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_regression.q" valueReference="122" description="the thesis&apos;s regression alpha0 + beta1 |dp| + beta2 sqrt|dp| + beta3 ln T, clipped at 0, from the high port to the low one (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_motoring.enabled" valueReference="123" description="switches on the effect of pump: two-quadrant pumping: where the pressure would drive the unit as a motor (w dp &lt; 0) it bypasses K_m dp, opening over the motoring speed w_c" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_motoring.K_m" valueReference="124" description="bypass coefficient of the unit driven as a motor" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_motoring.w_c" valueReference="125" description="motoring speed over which the bypass opens" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="2.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_motoring.q" valueReference="126" description="two-quadrant pumping: where the pressure would drive the unit as a motor (w dp &lt; 0) it bypasses K_m dp, opening over the motoring speed w_c (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous.enabled" valueReference="127" description="switches on the effect of pump: viscous friction torque B w" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous.B" valueReference="128" description="viscous friction coefficient" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous.T" valueReference="129" description="viscous friction torque B w (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous.T_visc" valueReference="130" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous_mu.enabled" valueReference="131" description="switches on the effect of pump: viscous friction torque K_v mu w, proportional to the oil&apos;s dynamic viscosity" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous_mu.K_v" valueReference="132" description="viscous loss per viscosity (torque / (mu w))" causality="parameter" variability="tunable">
      <Real unit="m3" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_viscous_mu.T" valueReference="133" description="viscous friction torque K_v mu w, proportional to the oil&apos;s dynamic viscosity (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_coulomb.enabled" valueReference="134" description="switches on the effect of pump: Coulomb friction torque T_c tanh(w / w_c)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_coulomb.T_c" valueReference="135" description="Coulomb friction torque" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_coulomb.w_c" valueReference="136" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_coulomb.T" valueReference="137" description="Coulomb friction torque T_c tanh(w / w_c) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_stribeck.enabled" valueReference="138" description="switches on the effect of pump: Stribeck breakaway torque T_s exp(-(w/w_s)^2) tanh(w / w_c) on top of Coulomb" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_stribeck.T_s" valueReference="139" description="breakaway torque above Coulomb" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_stribeck.w_s" valueReference="140" description="Stribeck speed" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="5.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_stribeck.w_c" valueReference="141" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="0.5" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_stribeck.T" valueReference="142" description="Stribeck breakaway torque T_s exp(-(w/w_s)^2) tanh(w / w_c) on top of Coulomb (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure.enabled" valueReference="143" description="switches on the effect of pump: friction torque proportional to the pressure load, c_p D |dp| tanh(w / w_c): a fraction of the unit&apos;s ideal torque" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure.c_p" valueReference="144" description="friction torque as a fraction of the ideal torque D |dp|" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure.w_c" valueReference="145" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure.T" valueReference="146" description="friction torque proportional to the pressure load, c_p D |dp| tanh(w / w_c): a fraction of the unit&apos;s ideal torque (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure_abs.enabled" valueReference="147" description="switches on the effect of pump: friction torque proportional to the pressure difference, K_m |dp| tanh(w / w_c) (K_m = c_p D)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure_abs.K_m" valueReference="148" description="torque per pressure difference" causality="parameter" variability="tunable">
      <Real unit="m3/rad" start="0.0" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure_abs.w_c" valueReference="149" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_pressure_abs.T" valueReference="150" description="friction torque proportional to the pressure difference, K_m |dp| tanh(w / w_c) (K_m = c_p D) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_hydrodynamic.enabled" valueReference="151" description="switches on the effect of pump: hydrodynamic (churning) torque K_h w |w|" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_hydrodynamic.K_h" valueReference="152" description="torque per speed squared" causality="parameter" variability="tunable">
      <Real unit="N.m.s2/rad2" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_hydrodynamic.T" valueReference="153" description="hydrodynamic (churning) torque K_h w |w| (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.enabled" valueReference="154" description="switches on the effect of pump: leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.K" valueReference="155" description="leakage coefficient the slopes are relative to" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s0" valueReference="156" description="slope relative to the magnitude, from this knot on at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s1" valueReference="157" description="slope relative to the magnitude, from this knot on at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s2" valueReference="158" description="slope relative to the magnitude, from this knot on at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s3" valueReference="159" description="slope relative to the magnitude, from this knot on at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s4" valueReference="160" description="slope relative to the magnitude, from this knot on at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s5" valueReference="161" description="slope relative to the magnitude, from this knot on at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s6" valueReference="162" description="slope relative to the magnitude, from this knot on at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.s7" valueReference="163" description="slope relative to the magnitude, from this knot on at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.dp_span" valueReference="164" description="pressure difference of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="Pa" start="20000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_table.q" valueReference="165" description="leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2 (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.enabled" valueReference="166" description="switches on the effect of pump: friction torque over the shaft&apos;s speed and the unit&apos;s pressure load, T_0 tanh(w / w_c) [L(|w|) + |dp| / dp_span M(|w|)], L through s0..s7 and M through r0..r7 at the knots w_span (k/7)^2 (no load away from a pump or motor)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.T_0" valueReference="167" description="torque scale of the curve" causality="parameter" variability="tunable">
      <Real unit="N.m" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s0" valueReference="168" description="level relative to the magnitude at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s1" valueReference="169" description="level relative to the magnitude at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s2" valueReference="170" description="level relative to the magnitude at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s3" valueReference="171" description="level relative to the magnitude at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s4" valueReference="172" description="level relative to the magnitude at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s5" valueReference="173" description="level relative to the magnitude at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s6" valueReference="174" description="level relative to the magnitude at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.s7" valueReference="175" description="level relative to the magnitude at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.r0" valueReference="176" description="excess at the load dp_span relative to the magnitude, at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.r1" valueReference="177" description="excess at the load dp_span relative to the magnitude, at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.r2" valueReference="178" description="excess at the load dp_span relative to the magnitude, at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.r3" valueReference="179" description="excess at the load dp_span relative to the magnitude, at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.r4" valueReference="180" description="excess at the load dp_span relative to the magnitude, at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.r5" valueReference="181" description="excess at the load dp_span relative to the magnitude, at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.r6" valueReference="182" description="excess at the load dp_span relative to the magnitude, at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.r7" valueReference="183" description="excess at the load dp_span relative to the magnitude, at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.w_span" valueReference="184" description="speed of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="300.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.dp_span" valueReference="185" description="pressure load at which the load curve M holds: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="Pa" start="20000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.w_c" valueReference="186" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque_loss_table.T" valueReference="187" description="friction torque over the shaft&apos;s speed and the unit&apos;s pressure load, T_0 tanh(w / w_c) [L(|w|) + |dp| / dp_span M(|w|)], L through s0..s7 and M through r0..r7 at the knots w_span (k/7)^2 (no load away from a pump or motor) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.d_piston" valueReference="188" description="piston diameter" causality="parameter" variability="fixed">
      <Real unit="m" start="0.11311966" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.d_rod" valueReference="189" description="rod diameter" causality="parameter" variability="fixed">
      <Real unit="m" start="0.06363098" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.stroke" valueReference="190" description="stroke" causality="parameter" variability="fixed">
      <Real unit="m" start="0.64" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.V_a0" valueReference="191" description="dead volume of chamber A at x = 0 (with its hose)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.001" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.V_b0" valueReference="192" description="dead volume of chamber B at x = stroke (with its hose)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.001" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.mass" valueReference="193" description="moving mass of piston, rod and the load carried by it" causality="parameter" variability="fixed">
      <Real unit="kg" start="1000.0" min="0.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.x0" valueReference="194" description="initial rod position" causality="parameter" variability="fixed">
      <Real unit="m" start="0.2" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.k_stop" valueReference="195" description="end-stop stiffness (0: no stops, or an end_stops part)" causality="parameter" variability="fixed">
      <Real unit="N/m" start="100000000.0" min="0.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.d_stop" valueReference="196" description="end-stop damping" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="100000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.d_rod_a" valueReference="197" description="diameter of a second rod through chamber A (0: single-rod cylinder)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_viscous.enabled" valueReference="198" description="switches on the effect of cylinder: viscous friction force b v" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_viscous.b" valueReference="199" description="viscous friction coefficient" causality="parameter" variability="tunable">
      <Real unit="N.s/m" start="5000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_viscous.F" valueReference="200" description="viscous friction force b v (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_viscous.F_visc" valueReference="201" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_internal.enabled" valueReference="202" description="switches on the effect of cylinder: laminar leakage K (p_a - p_b) across the piston" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_internal.K" valueReference="203" description="laminar leakage coefficient across the piston" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_internal.q" valueReference="204" description="laminar leakage K (p_a - p_b) across the piston (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_internal.q_visc" valueReference="205" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_rod_seal.enabled" valueReference="206" description="switches on the effect of cylinder: laminar leakage K (p_b - p_atm) past the rod seal, lost to the outside" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_rod_seal.K" valueReference="207" description="laminar leakage coefficient of the rod seal" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_rod_seal.q" valueReference="208" description="laminar leakage K (p_b - p_atm) past the rod seal, lost to the outside (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_rod_seal.q_visc" valueReference="209" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_coulomb.enabled" valueReference="210" description="switches on the effect of cylinder: Coulomb friction force F_c tanh(v / v_c)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_coulomb.F_c" valueReference="211" description="Coulomb friction force" causality="parameter" variability="tunable">
      <Real unit="N" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_coulomb.v_c" valueReference="212" description="velocity that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="m/s" start="0.001" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_coulomb.F" valueReference="213" description="Coulomb friction force F_c tanh(v / v_c) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_stribeck.enabled" valueReference="214" description="switches on the effect of cylinder: Stribeck breakaway force F_s exp(-(v/v_s)^2) tanh(v / v_c) on top of Coulomb" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_stribeck.F_s" valueReference="215" description="breakaway force above Coulomb" causality="parameter" variability="tunable">
      <Real unit="N" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_stribeck.v_s" valueReference="216" description="Stribeck velocity, over which the excess decays" causality="parameter" variability="tunable">
      <Real unit="m/s" start="0.005" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_stribeck.v_c" valueReference="217" description="velocity that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="m/s" start="0.001" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_stribeck.F" valueReference="218" description="Stribeck breakaway force F_s exp(-(v/v_s)^2) tanh(v / v_c) on top of Coulomb (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_pressure.enabled" valueReference="219" description="switches on the effect of cylinder: seal friction growing with the chamber pressures, k_pf ((p_a - p_atm) + (p_b - p_atm)) tanh(v / v_c)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_pressure.k_pf" valueReference="220" description="friction force per pascal of gauge chamber pressure" causality="parameter" variability="tunable">
      <Real unit="N/Pa" start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_pressure.v_c" valueReference="221" description="velocity that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="m/s" start="0.001" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_pressure.F" valueReference="222" description="seal friction growing with the chamber pressures, k_pf ((p_a - p_atm) + (p_b - p_atm)) tanh(v / v_c) (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.enabled" valueReference="223" description="switches on the effect of cylinder: friction force over the rod&apos;s speed, F_0 tanh(v / v_c) L(|v|), L piecewise linear through s0..s7 at the knots v_span (k/7)^2" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.F_0" valueReference="224" description="force scale of the curve" causality="parameter" variability="tunable">
      <Real unit="N" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.s0" valueReference="225" description="level relative to the magnitude at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.s1" valueReference="226" description="level relative to the magnitude at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.s2" valueReference="227" description="level relative to the magnitude at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.s3" valueReference="228" description="level relative to the magnitude at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.s4" valueReference="229" description="level relative to the magnitude at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.s5" valueReference="230" description="level relative to the magnitude at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.s6" valueReference="231" description="level relative to the magnitude at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.s7" valueReference="232" description="level relative to the magnitude at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.v_span" valueReference="233" description="speed of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="m/s" start="0.1" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.v_c" valueReference="234" description="velocity that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="m/s" start="0.001" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_table.F" valueReference="235" description="friction force over the rod&apos;s speed, F_0 tanh(v / v_c) L(|v|), L piecewise linear through s0..s7 at the knots v_span (k/7)^2 (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_table.enabled" valueReference="236" description="switches on the effect of cylinder: leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_table.K" valueReference="237" description="leakage coefficient the slopes are relative to" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_table.s0" valueReference="238" description="slope relative to the magnitude, from this knot on at knot 0 (zero)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_table.s1" valueReference="239" description="slope relative to the magnitude, from this knot on at knot 1 (span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_table.s2" valueReference="240" description="slope relative to the magnitude, from this knot on at knot 2 (4 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_table.s3" valueReference="241" description="slope relative to the magnitude, from this knot on at knot 3 (9 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_table.s4" valueReference="242" description="slope relative to the magnitude, from this knot on at knot 4 (16 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_table.s5" valueReference="243" description="slope relative to the magnitude, from this knot on at knot 5 (25 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_table.s6" valueReference="244" description="slope relative to the magnitude, from this knot on at knot 6 (36 span / 49)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_table.s7" valueReference="245" description="slope relative to the magnitude, from this knot on at knot 7 (the span)" causality="parameter" variability="tunable">
      <Real unit="1" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_table.dp_span" valueReference="246" description="pressure difference of the last knot: the range the curve covers" causality="parameter" variability="tunable">
      <Real unit="Pa" start="20000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.leak_table.q" valueReference="247" description="leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2 (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_lugre.enabled" valueReference="248" description="switches on the effect of cylinder: LuGre friction force sigma0 z + sigma1 dz/dt, dz/dt = v - sigma0 |v| z / g(v), g = F_c (1 + (r_s - 1) exp(-(v/v_s)^2)): presliding, Stribeck curve, frictional lag" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_lugre.F_c" valueReference="249" description="Coulomb force" causality="parameter" variability="tunable">
      <Real unit="N" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_lugre.r_s" valueReference="250" description="static (breakaway) over Coulomb force, F_s / F_c" causality="parameter" variability="tunable">
      <Real unit="1" start="1.5" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_lugre.v_s" valueReference="251" description="Stribeck velocity" causality="parameter" variability="tunable">
      <Real unit="m/s" start="0.001" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_lugre.sigma0" valueReference="252" description="bristle stiffness" causality="parameter" variability="tunable">
      <Real unit="N/m" start="30000000.0" min="0.0" max="1000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_lugre.sigma1" valueReference="253" description="bristle damping" causality="parameter" variability="tunable">
      <Real unit="N.s/m" start="5480.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_lugre.F" valueReference="254" description="LuGre friction force sigma0 z + sigma1 dz/dt, dz/dt = v - sigma0 |v| z / g(v), g = F_c (1 + (r_s - 1) exp(-(v/v_s)^2)): presliding, Stribeck curve, frictional lag (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="lhv_A.area" valueReference="255" description="fully open area" causality="parameter" variability="fixed">
      <Real unit="m2" start="0.0002" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="lhv_A.leak_laminar.enabled" valueReference="256" description="switches on the effect of lhv_A: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="lhv_A.leak_laminar.K" valueReference="257" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="lhv_A.leak_laminar.q" valueReference="258" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="lhv_A.leak_laminar.q_visc" valueReference="259" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="lhv_B.area" valueReference="260" description="fully open area" causality="parameter" variability="fixed">
      <Real unit="m2" start="0.0002" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="lhv_B.leak_laminar.enabled" valueReference="261" description="switches on the effect of lhv_B: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="lhv_B.leak_laminar.K" valueReference="262" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="lhv_B.leak_laminar.q" valueReference="263" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="lhv_B.leak_laminar.q_visc" valueReference="264" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pocv_A.area" valueReference="265" description="fully open area" causality="parameter" variability="fixed">
      <Real unit="m2" start="0.0001" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pocv_A.leak_laminar.enabled" valueReference="266" description="switches on the effect of pocv_A: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pocv_A.leak_laminar.K" valueReference="267" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="pocv_A.leak_laminar.q" valueReference="268" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pocv_A.leak_laminar.q_visc" valueReference="269" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pocv_B.area" valueReference="270" description="fully open area" causality="parameter" variability="fixed">
      <Real unit="m2" start="0.0001" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="pocv_B.leak_laminar.enabled" valueReference="271" description="switches on the effect of pocv_B: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pocv_B.leak_laminar.K" valueReference="272" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="pocv_B.leak_laminar.q" valueReference="273" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pocv_B.leak_laminar.q_visc" valueReference="274" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.p_set" valueReference="275" description="setting (pressure difference)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="28000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.gain" valueReference="276" description="flow gain above the setting" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.leak_laminar.enabled" valueReference="277" description="switches on the effect of relief_A: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.leak_laminar.K" valueReference="278" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.leak_laminar.q" valueReference="279" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.leak_laminar.q_visc" valueReference="280" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.p_set" valueReference="281" description="setting (pressure difference)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="28000000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.gain" valueReference="282" description="flow gain above the setting" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.leak_laminar.enabled" valueReference="283" description="switches on the effect of relief_B: laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.leak_laminar.K" valueReference="284" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="0.0" min="0.0" max="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.leak_laminar.q" valueReference="285" description="laminar leakage K dp across a unit&apos;s gaps or a valve&apos;s seat (the effect&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.leak_laminar.q_visc" valueReference="286" description="the part of the effect&apos;s output that the oil&apos;s viscosity change makes (0 at the reference temperature)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="accumulator.V_gas" valueReference="287" description="gas volume at precharge (the accumulator&apos;s size)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.006" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="accumulator.p_pre" valueReference="288" description="absolute precharge pressure" causality="parameter" variability="fixed">
      <Real unit="Pa" start="550000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="accumulator.n" valueReference="289" description="polytropic exponent of the gas" causality="parameter" variability="fixed">
      <Real unit="1" start="1.4" min="1.0" max="1.67"/>
    </ScalarVariable>
    <ScalarVariable name="accumulator.margin" valueReference="290" description="fraction of the gas volume left when full" causality="parameter" variability="fixed">
      <Real unit="1" start="0.1" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="A.p0" valueReference="291" description="initial absolute pressure of node A" causality="parameter" variability="fixed">
      <Real unit="Pa" start="6032139.3" min="1000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="B.p0" valueReference="292" description="initial absolute pressure of node B" causality="parameter" variability="fixed">
      <Real unit="Pa" start="1500000.0" min="1000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="PA.p0" valueReference="293" description="initial absolute pressure of node PA" causality="parameter" variability="fixed">
      <Real unit="Pa" start="6032139.3" min="1000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="PB.p0" valueReference="294" description="initial absolute pressure of node PB" causality="parameter" variability="fixed">
      <Real unit="Pa" start="1500000.0" min="1000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="ACC.p0" valueReference="295" description="initial absolute pressure of node ACC" causality="parameter" variability="fixed">
      <Real unit="Pa" start="1500000.0" min="1000.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.beta_oil" valueReference="296" description="bulk modulus of the oil without air" causality="parameter" variability="tunable">
      <Real unit="Pa" start="1500000000.0" min="10000000.0" max="10000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.density" valueReference="297" description="oil density at the reference temperature" causality="parameter" variability="tunable">
      <Real unit="kg/m3" start="870.0" min="500.0" max="2000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.expansion" valueReference="298" description="volumetric thermal expansion of the oil" causality="parameter" variability="tunable">
      <Real unit="1/K" start="0.0007" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.temperature" valueReference="299" description="reference temperature: the oil&apos;s, unless it heats, and the one at which the viscosity-dependent coefficients hold" causality="parameter" variability="tunable">
      <Real unit="K" start="293.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.nu_1" valueReference="300" description="kinematic viscosity at T_1 (ASTM D341 through two points)" causality="parameter" variability="tunable">
      <Real unit="m2/s" start="4.6e-5" min="1e-6" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.T_1" valueReference="301" description="temperature of nu_1" causality="parameter" variability="tunable">
      <Real unit="K" start="313.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.nu_2" valueReference="302" description="kinematic viscosity at T_2" causality="parameter" variability="tunable">
      <Real unit="m2/s" start="6.8e-6" min="1e-6" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.T_2" valueReference="303" description="temperature of nu_2" causality="parameter" variability="tunable">
      <Real unit="K" start="373.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.entrained_air.enabled" valueReference="304" description="switches on the effect of the oil: entrained air in the oil (Nykanen bulk modulus, floored at 1e-3 beta_oil)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.entrained_air.X0" valueReference="305" description="volume fraction of free air at p_ref" causality="parameter" variability="tunable">
      <Real unit="1" start="0.02" min="0.0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.entrained_air.n_air" valueReference="306" description="polytropic exponent of the air" causality="parameter" variability="tunable">
      <Real unit="1" start="1.4" min="1.0" max="1.67"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.entrained_air.p_ref" valueReference="307" description="absolute pressure at which X0 is given" causality="parameter" variability="tunable">
      <Real unit="Pa" start="100000.0" min="10000.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.enabled" valueReference="308" description="switches on the effect of the oil: oil heated by the plant&apos;s losses: C dT/dt = P_loss - (T - T_sur)/R_th; it thins (ASTM D341)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.inv_C" valueReference="309" description="inverse heat capacity 1/C of the oil and the parts it heats (0: the oil keeps T0)" causality="parameter" variability="tunable">
      <Real unit="K/J" start="0.005" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.R_th" valueReference="310" description="thermal resistance from the oil to the surroundings" causality="parameter" variability="tunable">
      <Real unit="K/W" start="1.0" min="0.0001" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.T_sur" valueReference="311" description="temperature of the surroundings" causality="parameter" variability="tunable">
      <Real unit="K" start="313.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.heating.T0" valueReference="312" description="initial oil temperature" causality="parameter" variability="tunable">
      <Real unit="K" start="313.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="thermal.oil_mass" valueReference="313" description="oil mass of the circuit (heat capacity c_p(T) = 1807 + 4.21 (T - 273.15) J/(kg K))" causality="parameter" variability="fixed">
      <Real unit="kg" start="7.39" min="0.01" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="thermal.steel_mass" valueReference="314" description="steel mass that shares the oil&apos;s temperature" causality="parameter" variability="fixed">
      <Real unit="kg" start="160.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="thermal.ambient" valueReference="315" description="surrounding air temperature" causality="parameter" variability="fixed">
      <Real unit="K" start="293.15" min="200.0" max="400.0"/>
    </ScalarVariable>
    <ScalarVariable name="thermal.T0" valueReference="316" description="initial oil temperature" causality="parameter" variability="fixed">
      <Real unit="K" start="293.15" min="200.0" max="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="thermal.convection_factor" valueReference="317" description="scales every convection coefficient" causality="parameter" variability="fixed">
      <Real unit="1" start="1.0" min="0.001" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="thermal.R_th" valueReference="318" description="one constant thermal resistance to ambient; 0: the wheel-loader EHA&apos;s four elements (pump, hoses, cylinder, accumulator)" causality="parameter" variability="fixed">
      <Real unit="K/W" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="thermal.T" valueReference="319" description="oil temperature (the viscosity follows it; fluid.temperature is then unused)" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <ScalarVariable name="thermal.P_rejected" valueReference="320" description="heat shed to the ambient by convection and radiation" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="solver.rtol" valueReference="321" description="relative tolerance of the embedded integrator, used unless fmi2SetupExperiment defines one" causality="parameter" variability="fixed">
      <Real unit="1" start="1e-6" min="1e-12" max="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="shaft.w" valueReference="322" description="speed of shaft (a state)" causality="local" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rod.x" valueReference="323" description="position of rod (a state)" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rod.v" valueReference="324" description="speed of rod (a state)" causality="local" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="drive.state.i_d" valueReference="325" description="d-axis current of drive (a state)" causality="local" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="drive.state.i_q" valueReference="326" description="q-axis current of drive (a state)" causality="local" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="drive.state.z_d" valueReference="327" description="current loop integral, d of drive (a state)" causality="local" variability="continuous">
      <Real unit="A.s"/>
    </ScalarVariable>
    <ScalarVariable name="drive.state.z_q" valueReference="328" description="current loop integral, q of drive (a state)" causality="local" variability="continuous">
      <Real unit="A.s"/>
    </ScalarVariable>
    <ScalarVariable name="drive.state.z_w" valueReference="329" description="speed loop integral of drive (a state)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="drive.state.p_f" valueReference="330" description="low-passed load pressure of drive (a state)" causality="local" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.friction_lugre.z" valueReference="331" description="mean bristle deflection of cylinder (a state)" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="lhv_A.state.opening" valueReference="332" description="opening of lhv_A (a state)" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="lhv_B.state.opening" valueReference="333" description="opening of lhv_B (a state)" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="pocv_A.state.opening" valueReference="334" description="opening of pocv_A (a state)" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="pocv_B.state.opening" valueReference="335" description="opening of pocv_B (a state)" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(A.p)" valueReference="336" description="rate of change of A.p" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="9"/>
    </ScalarVariable>
    <ScalarVariable name="der(B.p)" valueReference="337" description="rate of change of B.p" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="10"/>
    </ScalarVariable>
    <ScalarVariable name="der(PA.p)" valueReference="338" description="rate of change of PA.p" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="11"/>
    </ScalarVariable>
    <ScalarVariable name="der(PB.p)" valueReference="339" description="rate of change of PB.p" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="12"/>
    </ScalarVariable>
    <ScalarVariable name="der(ACC.p)" valueReference="340" description="rate of change of ACC.p" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="13"/>
    </ScalarVariable>
    <ScalarVariable name="der(shaft.w)" valueReference="341" description="rate of change of shaft.w" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="323"/>
    </ScalarVariable>
    <ScalarVariable name="der(rod.x)" valueReference="342" description="rate of change of rod.x" causality="local" variability="continuous">
      <Real unit="m/s" derivative="324"/>
    </ScalarVariable>
    <ScalarVariable name="der(rod.v)" valueReference="343" description="rate of change of rod.v" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="325"/>
    </ScalarVariable>
    <ScalarVariable name="der(drive.state.i_d)" valueReference="344" description="rate of change of drive.state.i_d" causality="local" variability="continuous">
      <Real unit="A/s" derivative="326"/>
    </ScalarVariable>
    <ScalarVariable name="der(drive.state.i_q)" valueReference="345" description="rate of change of drive.state.i_q" causality="local" variability="continuous">
      <Real unit="A/s" derivative="327"/>
    </ScalarVariable>
    <ScalarVariable name="der(drive.state.z_d)" valueReference="346" description="rate of change of drive.state.z_d" causality="local" variability="continuous">
      <Real unit="A" derivative="328"/>
    </ScalarVariable>
    <ScalarVariable name="der(drive.state.z_q)" valueReference="347" description="rate of change of drive.state.z_q" causality="local" variability="continuous">
      <Real unit="A" derivative="329"/>
    </ScalarVariable>
    <ScalarVariable name="der(drive.state.z_w)" valueReference="348" description="rate of change of drive.state.z_w" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="330"/>
    </ScalarVariable>
    <ScalarVariable name="der(drive.state.p_f)" valueReference="349" description="rate of change of drive.state.p_f" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="331"/>
    </ScalarVariable>
    <ScalarVariable name="der(cylinder.friction_lugre.z)" valueReference="350" description="rate of change of cylinder.friction_lugre.z" causality="local" variability="continuous">
      <Real unit="m/s" derivative="332"/>
    </ScalarVariable>
    <ScalarVariable name="der(lhv_A.state.opening)" valueReference="351" description="rate of change of lhv_A.state.opening" causality="local" variability="continuous">
      <Real unit="1/s" derivative="333"/>
    </ScalarVariable>
    <ScalarVariable name="der(lhv_B.state.opening)" valueReference="352" description="rate of change of lhv_B.state.opening" causality="local" variability="continuous">
      <Real unit="1/s" derivative="334"/>
    </ScalarVariable>
    <ScalarVariable name="der(pocv_A.state.opening)" valueReference="353" description="rate of change of pocv_A.state.opening" causality="local" variability="continuous">
      <Real unit="1/s" derivative="335"/>
    </ScalarVariable>
    <ScalarVariable name="der(pocv_B.state.opening)" valueReference="354" description="rate of change of pocv_B.state.opening" causality="local" variability="continuous">
      <Real unit="1/s" derivative="336"/>
    </ScalarVariable>
    <ScalarVariable name="der(thermal.T)" valueReference="355" description="rate of change of thermal.T" causality="local" variability="continuous">
      <Real unit="K/s" derivative="320"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_supplied)" valueReference="356" description="rate of change of energy.E_supplied" causality="local" variability="continuous">
      <Real unit="W" derivative="74"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_regenerated)" valueReference="357" description="rate of change of energy.E_regenerated" causality="local" variability="continuous">
      <Real unit="W" derivative="75"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_delivered)" valueReference="358" description="rate of change of energy.E_delivered" causality="local" variability="continuous">
      <Real unit="W" derivative="76"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_assisted)" valueReference="359" description="rate of change of energy.E_assisted" causality="local" variability="continuous">
      <Real unit="W" derivative="77"/>
    </ScalarVariable>
    <ScalarVariable name="der(energy.E_loss)" valueReference="360" description="rate of change of energy.E_loss" causality="local" variability="continuous">
      <Real unit="W" derivative="78"/>
    </ScalarVariable>
    <ScalarVariable name="A.p_start" valueReference="361" description="initial absolute pressure of node A when a run restarts from a measured state; 0: none (p0 and the plant at rest decide)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="B.p_start" valueReference="362" description="initial absolute pressure of node B when a run restarts from a measured state; 0: none (p0 and the plant at rest decide)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="PA.p_start" valueReference="363" description="initial absolute pressure of node PA when a run restarts from a measured state; 0: none (p0 and the plant at rest decide)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="PB.p_start" valueReference="364" description="initial absolute pressure of node PB when a run restarts from a measured state; 0: none (p0 and the plant at rest decide)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="ACC.p_start" valueReference="365" description="initial absolute pressure of node ACC when a run restarts from a measured state; 0: none (p0 and the plant at rest decide)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="shaft.w_start" valueReference="366" description="initial speed of shaft when a run restarts from a measured state (0: at rest)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rod.v_start" valueReference="367" description="initial speed of rod when a run restarts from a measured state (0: at rest)" causality="parameter" variability="fixed">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="109"/>
      <Unknown index="113"/>
      <Unknown index="116"/>
      <Unknown index="123"/>
      <Unknown index="127"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="134"/>
      <Unknown index="138"/>
      <Unknown index="143"/>
      <Unknown index="147"/>
      <Unknown index="151"/>
      <Unknown index="154"/>
      <Unknown index="166"/>
      <Unknown index="188"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="214"/>
      <Unknown index="219"/>
      <Unknown index="223"/>
      <Unknown index="236"/>
      <Unknown index="248"/>
      <Unknown index="255"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
    </Outputs>
    <Derivatives>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
    </Derivatives>
    <InitialUnknowns>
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
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="109"/>
      <Unknown index="113"/>
      <Unknown index="116"/>
      <Unknown index="123"/>
      <Unknown index="127"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="134"/>
      <Unknown index="138"/>
      <Unknown index="143"/>
      <Unknown index="147"/>
      <Unknown index="151"/>
      <Unknown index="154"/>
      <Unknown index="166"/>
      <Unknown index="188"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="214"/>
      <Unknown index="219"/>
      <Unknown index="223"/>
      <Unknown index="236"/>
      <Unknown index="248"/>
      <Unknown index="255"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
