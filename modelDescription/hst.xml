<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="hst" guid="{669ea5e2-0449-f740-856b-e67f9136c746}" description="Hydrostatic transmission: variable pump 10.55 cm3/rev, motor 10.55 cm3/rev with a flywheel, boost pump with relief, four check valves, cross-port relief" generationTool="eha 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="hst" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
        <Effect name="motor.leak_laminar" switch="motor.leak_laminar.enabled" magnitude="motor.leak_laminar.K" fit="motor.leak_laminar.K"/>
        <Effect name="motor.torque_coulomb" switch="motor.torque_coulomb.enabled" magnitude="motor.torque_coulomb.T_c" fit="motor.torque_coulomb.T_c"/>
        <Effect name="motor.torque_pressure" switch="motor.torque_pressure.enabled" magnitude="motor.torque_pressure.K_m" fit="motor.torque_pressure.K_m"/>
        <Effect name="motor.torque_viscous_mu" switch="motor.torque_viscous_mu.enabled" magnitude="motor.torque_viscous_mu.K_v" fit="motor.torque_viscous_mu.K_v"/>
        <Effect name="motor.torque_hydrodynamic" switch="motor.torque_hydrodynamic.enabled" magnitude="motor.torque_hydrodynamic.K_h" fit="motor.torque_hydrodynamic.K_h"/>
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
      </Annotations>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="drive.speed" valueReference="0" description="imposed shaft speed" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.fraction" valueReference="1" description="displacement fraction of D_max, clamped to [-1, 1]" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="flywheel.load_torque" valueReference="2" description="load torque, + opposing positive rotation" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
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
    <ScalarVariable name="drive.torque" valueReference="8" description="torque the drive delivers to hold the speed (drive)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="drive.P_shaft" valueReference="9" description="mechanical power delivered (drive)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="drive.P_loss" valueReference="10" description="power dissipated in drive" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump.q" valueReference="11" description="net flow from a to b (geometric flow minus leakage) (pump)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.q_leak" valueReference="12" description="total leakage from b back to a (pump)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.torque" valueReference="13" description="torque the unit takes from its shaft (negative when it drives the shaft) (pump)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump.speed" valueReference="14" description="shaft speed (pump)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump.P_hyd" valueReference="15" description="hydraulic power q (p_b - p_a) delivered (pump)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump.P_shaft" valueReference="16" description="mechanical power torque * speed taken from the shaft (pump)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump.P_loss" valueReference="17" description="power dissipated in pump" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump_drain.q" valueReference="18" description="flow from a to b (pump_drain)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_drain.P_loss" valueReference="19" description="power dissipated in pump_drain" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor.q" valueReference="20" description="net flow from a to b (geometric flow minus leakage) (motor)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.q_leak" valueReference="21" description="total leakage from b back to a (motor)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque" valueReference="22" description="torque the unit takes from its shaft (negative when it drives the shaft) (motor)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.speed" valueReference="23" description="shaft speed (motor)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.P_hyd" valueReference="24" description="hydraulic power q (p_b - p_a) delivered (motor)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor.P_shaft" valueReference="25" description="mechanical power torque * speed taken from the shaft (motor)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor.P_loss" valueReference="26" description="power dissipated in motor" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="motor_drain.q" valueReference="27" description="flow from a to b (motor_drain)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor_drain.P_loss" valueReference="28" description="power dissipated in motor_drain" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="flywheel.speed" valueReference="29" description="shaft speed (flywheel)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="flywheel.P_loss" valueReference="30" description="power dissipated in flywheel" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="boost.q" valueReference="31" description="net flow from a to b (geometric flow minus leakage) (boost)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost.q_leak" valueReference="32" description="total leakage from b back to a (boost)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost.torque" valueReference="33" description="torque the unit takes from its shaft (negative when it drives the shaft) (boost)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="boost.speed" valueReference="34" description="shaft speed (boost)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost.P_hyd" valueReference="35" description="hydraulic power q (p_b - p_a) delivered (boost)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="boost.P_shaft" valueReference="36" description="mechanical power torque * speed taken from the shaft (boost)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="boost.P_loss" valueReference="37" description="power dissipated in boost" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="boost_relief.q" valueReference="38" description="flow from a to b (boost_relief)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="boost_relief.P_loss" valueReference="39" description="power dissipated in boost_relief" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_1.q" valueReference="40" description="flow from a to b (makeup_1)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_1.P_loss" valueReference="41" description="power dissipated in makeup_1" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_2.q" valueReference="42" description="flow from a to b (makeup_2)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_2.P_loss" valueReference="43" description="power dissipated in makeup_2" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_1.q" valueReference="44" description="flow from a to b (relief_check_1)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_1.P_loss" valueReference="45" description="power dissipated in relief_check_1" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_2.q" valueReference="46" description="flow from a to b (relief_check_2)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_2.P_loss" valueReference="47" description="power dissipated in relief_check_2" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="cross_relief.q" valueReference="48" description="flow from a to b (cross_relief)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="cross_relief.P_loss" valueReference="49" description="power dissipated in cross_relief" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="tank.P_loss" valueReference="50" description="power dissipated in tank" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.P_supplied" valueReference="51" description="power the drives supply (negative: regenerating)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.P_delivered" valueReference="52" description="power delivered to external loads (negative: the loads drive)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.P_loss" valueReference="53" description="power dissipated in all components" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_stored" valueReference="54" description="energy stored since the start (kinetic, height, gas, oil): supplied - regenerated - delivered + assisted - loss" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.eta_cycle" valueReference="55" description="cycle efficiency: (E_delivered + E_regenerated) / (E_supplied + E_assisted), useful out over in for resistive and assistive phases" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_supplied" valueReference="56" description="energy the drives supplied while motoring" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_regenerated" valueReference="57" description="energy the drives took back while regenerating" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_delivered" valueReference="58" description="energy delivered to external loads (resistive phases)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_assisted" valueReference="59" description="energy external loads gave to the plant (assistive phases)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_loss" valueReference="60" description="energy dissipated in the components" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="pump.D" valueReference="61" description="geometric displacement per revolution" causality="parameter" variability="fixed">
      <Real unit="m3/rev" start="1.055e-5" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar.enabled" valueReference="62" description="switches on the term of pump: laminar leakage K dp across the unit" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar.K" valueReference="63" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="1.48167e-11" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump.leak_laminar.q" valueReference="64" description="laminar leakage K dp across the unit (the term&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_drain.K" valueReference="65" description="leakage coefficient" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="1e-13" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.D" valueReference="66" description="geometric displacement per revolution" causality="parameter" variability="fixed">
      <Real unit="m3/rev" start="1.055e-5" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_laminar.enabled" valueReference="67" description="switches on the term of motor: laminar leakage K dp across the unit" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_laminar.K" valueReference="68" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="9.25e-12" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.leak_laminar.q" valueReference="69" description="laminar leakage K dp across the unit (the term&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_coulomb.enabled" valueReference="70" description="switches on the term of motor: Coulomb friction torque T_c sign(w)" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_coulomb.T_c" valueReference="71" description="Coulomb friction torque" causality="parameter" variability="tunable">
      <Real unit="N.m" start="1.691" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_coulomb.w_c" valueReference="72" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_coulomb.T" valueReference="73" description="Coulomb friction torque T_c sign(w) (the term&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_pressure.enabled" valueReference="74" description="switches on the term of motor: pressure-proportional friction torque K_m |dp| sign(w)" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_pressure.K_m" valueReference="75" description="torque per pressure difference" causality="parameter" variability="tunable">
      <Real unit="m3/rad" start="1e-8" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_pressure.w_c" valueReference="76" description="speed that smooths the sign" causality="parameter" variability="tunable">
      <Real unit="rad/s" start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_pressure.T" valueReference="77" description="pressure-proportional friction torque K_m |dp| sign(w) (the term&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_viscous_mu.enabled" valueReference="78" description="switches on the term of motor: viscous friction torque K_v mu w, proportional to the oil&apos;s dynamic viscosity" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_viscous_mu.K_v" valueReference="79" description="viscous loss per viscosity (torque / (mu w))" causality="parameter" variability="tunable">
      <Real unit="m3" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_viscous_mu.T" valueReference="80" description="viscous friction torque K_v mu w, proportional to the oil&apos;s dynamic viscosity (the term&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_hydrodynamic.enabled" valueReference="81" description="switches on the term of motor: hydrodynamic (churning) torque K_h w |w|" causality="parameter" variability="tunable">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_hydrodynamic.K_h" valueReference="82" description="torque per speed squared" causality="parameter" variability="tunable">
      <Real unit="N.m.s2/rad2" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_hydrodynamic.T" valueReference="83" description="hydrodynamic (churning) torque K_h w |w| (the term&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor_drain.K" valueReference="84" description="leakage coefficient" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="1e-13" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="flywheel.J" valueReference="85" description="moment of inertia" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.1635" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="flywheel.B" valueReference="86" description="viscous loss" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost.D" valueReference="87" description="geometric displacement per revolution" causality="parameter" variability="fixed">
      <Real unit="m3/rev" start="1.76e-6" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost_relief.p_set" valueReference="88" description="setting (pressure difference)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="1000000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost_relief.gain" valueReference="89" description="flow gain above the setting" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_1.p_crack" valueReference="90" description="cracking pressure difference" causality="parameter" variability="fixed">
      <Real unit="Pa" start="34500.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_1.gain" valueReference="91" description="flow gain above cracking" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_2.p_crack" valueReference="92" description="cracking pressure difference" causality="parameter" variability="fixed">
      <Real unit="Pa" start="34500.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="makeup_2.gain" valueReference="93" description="flow gain above cracking" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_1.p_crack" valueReference="94" description="cracking pressure difference" causality="parameter" variability="fixed">
      <Real unit="Pa" start="34500.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_1.gain" valueReference="95" description="flow gain above cracking" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_2.p_crack" valueReference="96" description="cracking pressure difference" causality="parameter" variability="fixed">
      <Real unit="Pa" start="34500.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="relief_check_2.gain" valueReference="97" description="flow gain above cracking" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cross_relief.p_set" valueReference="98" description="setting (pressure difference)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="7500000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cross_relief.gain" valueReference="99" description="flow gain above the setting" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tank.p" valueReference="100" description="absolute pressure of the reservoir" causality="parameter" variability="fixed">
      <Real unit="Pa" start="100000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.beta_oil" valueReference="101" description="bulk modulus of the oil without air" causality="parameter" variability="fixed">
      <Real unit="Pa" start="1500000000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.X0" valueReference="102" description="free-air volume fraction at p_ref (Nykanen model; 0: constant beta_oil)" causality="parameter" variability="fixed">
      <Real unit="1" start="0.0" min="0.0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.n_air" valueReference="103" description="polytropic exponent of the entrained air" causality="parameter" variability="fixed">
      <Real unit="1" start="1.4" min="1.0" max="1.67"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.p_ref" valueReference="104" description="absolute pressure at which X0 is given" causality="parameter" variability="fixed">
      <Real unit="Pa" start="100000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.density" valueReference="105" description="oil density" causality="parameter" variability="fixed">
      <Real unit="kg/m3" start="875.2" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.temperature" valueReference="106" description="oil temperature" causality="parameter" variability="fixed">
      <Real unit="K" start="313.15" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.nu_1" valueReference="107" description="kinematic viscosity at T_1 (ASTM D341 through two points)" causality="parameter" variability="fixed">
      <Real unit="m2/s" start="3.2e-5" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.T_1" valueReference="108" description="temperature of nu_1" causality="parameter" variability="fixed">
      <Real unit="K" start="313.15" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.nu_2" valueReference="109" description="kinematic viscosity at T_2" causality="parameter" variability="fixed">
      <Real unit="m2/s" start="6.3e-6" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.T_2" valueReference="110" description="temperature of nu_2" causality="parameter" variability="fixed">
      <Real unit="K" start="373.15" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.rtol" valueReference="111" description="relative tolerance of the embedded integrator, used unless fmi2SetupExperiment defines one" causality="parameter" variability="fixed">
      <Real unit="1" start="1e-6" min="0.0" max="1.0"/>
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
      <Unknown index="65"/>
      <Unknown index="70"/>
      <Unknown index="74"/>
      <Unknown index="78"/>
      <Unknown index="81"/>
      <Unknown index="84"/>
    </Outputs>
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
      <Unknown index="65"/>
      <Unknown index="70"/>
      <Unknown index="74"/>
      <Unknown index="78"/>
      <Unknown index="81"/>
      <Unknown index="84"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
