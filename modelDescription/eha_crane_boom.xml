<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="eha_crane_boom" guid="{b15e77b6-5562-49e8-e6a9-92fbcb12b23d}" description="Reference EHA of the test crane lifting its boom (cylinder between two pivots, boom and payload masses, LuGre friction)" generationTool="eha 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="eha_crane_boom" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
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
    <Unit name="m2/s">
      <BaseUnit m="2" s="-1"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
    </Unit>
    <Unit name="m3/(Pa.rad)">
      <BaseUnit kg="-1" m="4" s="2" rad="-1"/>
    </Unit>
    <Unit name="m3/(s.Pa)">
      <BaseUnit kg="-1" m="4" s="1"/>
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
        <Effect name="pump_A.leak_laminar" switch="pump_A.leak_laminar.enabled" magnitude="pump_A.leak_laminar.K" fit="pump_A.leak_laminar.K"/>
        <Effect name="pump_A.leak_speed" switch="pump_A.leak_speed.enabled" magnitude="pump_A.leak_speed.C" fit="pump_A.leak_speed.C"/>
        <Effect name="pump_A.torque_viscous" switch="pump_A.torque_viscous.enabled" magnitude="pump_A.torque_viscous.B" fit="pump_A.torque_viscous.B"/>
        <Effect name="pump_B.leak_laminar" switch="pump_B.leak_laminar.enabled" magnitude="pump_B.leak_laminar.K" fit="pump_B.leak_laminar.K"/>
        <Effect name="pump_B.leak_speed" switch="pump_B.leak_speed.enabled" magnitude="pump_B.leak_speed.C" fit="pump_B.leak_speed.C"/>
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
      </Annotations>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="drive.speed" valueReference="0" description="imposed shaft speed" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.load_force" valueReference="1" description="external load on the rod, + opposing extension" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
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
    <ScalarVariable name="drive.torque" valueReference="5" description="torque the drive delivers to hold the speed (drive)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="drive.P_shaft" valueReference="6" description="mechanical power delivered (drive)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="drive.P_loss" valueReference="7" description="power dissipated in drive" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.q" valueReference="8" description="net flow from a to b (geometric flow minus leakage) (pump_A)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.q_leak" valueReference="9" description="total leakage from b back to a (pump_A)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque" valueReference="10" description="torque the unit takes from its shaft (negative when it drives the shaft) (pump_A)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.speed" valueReference="11" description="shaft speed (pump_A)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.P_hyd" valueReference="12" description="hydraulic power q (p_b - p_a) delivered (pump_A)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.P_shaft" valueReference="13" description="mechanical power torque * speed taken from the shaft (pump_A)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.P_loss" valueReference="14" description="power dissipated in pump_A" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.q" valueReference="15" description="net flow from a to b (geometric flow minus leakage) (pump_B)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.q_leak" valueReference="16" description="total leakage from b back to a (pump_B)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.torque" valueReference="17" description="torque the unit takes from its shaft (negative when it drives the shaft) (pump_B)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.speed" valueReference="18" description="shaft speed (pump_B)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.P_hyd" valueReference="19" description="hydraulic power q (p_b - p_a) delivered (pump_B)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.P_shaft" valueReference="20" description="mechanical power torque * speed taken from the shaft (pump_B)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.P_loss" valueReference="21" description="power dissipated in pump_B" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.x" valueReference="22" description="rod position from the retracted stop (cylinder)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.v" valueReference="23" description="rod velocity, + extending (cylinder)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.F_pressure" valueReference="24" description="pressure force on the piston, + extending (cylinder)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.F_friction" valueReference="25" description="friction force of the enabled terms, + opposing extension (cylinder)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.F_end" valueReference="26" description="end-stop force, + extending (cylinder)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.P_cylinder" valueReference="27" description="power of the chamber pressures on the piston, F_pressure v (cylinder)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.P_loss" valueReference="28" description="power dissipated in cylinder" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="friction.F" valueReference="29" description="friction force, + opposing extension (friction)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="friction.P_loss" valueReference="30" description="power dissipated in friction" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="boom.theta" valueReference="31" description="boom angle from the horizontal (boom)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="boom.F_gravity" valueReference="32" description="rod force that holds the boom against gravity (boom)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="boom.P_loss" valueReference="33" description="power dissipated in boom" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="accumulator.V_oil" valueReference="34" description="oil volume inside (accumulator)" causality="output" variability="continuous">
      <Real unit="m3"/>
    </ScalarVariable>
    <ScalarVariable name="accumulator.p" valueReference="35" description="oil (and gas) pressure (accumulator)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="accumulator.P_loss" valueReference="36" description="power dissipated in accumulator" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="check_A.q" valueReference="37" description="flow from a to b (check_A)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="check_A.P_loss" valueReference="38" description="power dissipated in check_A" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="check_B.q" valueReference="39" description="flow from a to b (check_B)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="check_B.P_loss" valueReference="40" description="power dissipated in check_B" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.q" valueReference="41" description="flow from a to b (relief_A)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.P_loss" valueReference="42" description="power dissipated in relief_A" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.q" valueReference="43" description="flow from a to b (relief_B)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.P_loss" valueReference="44" description="power dissipated in relief_B" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.P_supplied" valueReference="45" description="power the drives supply (negative: regenerating)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.P_delivered" valueReference="46" description="power delivered to external loads (negative: the loads drive)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.P_loss" valueReference="47" description="power dissipated in all components" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_stored" valueReference="48" description="energy stored since the start (kinetic, height, gas, oil): supplied - regenerated - delivered + assisted - loss" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.eta_cycle" valueReference="49" description="cycle efficiency: (E_delivered + E_regenerated) / (E_supplied + E_assisted), useful out over in for resistive and assistive phases" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_supplied" valueReference="50" description="energy the drives supplied while motoring" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_regenerated" valueReference="51" description="energy the drives took back while regenerating" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_delivered" valueReference="52" description="energy delivered to external loads (resistive phases)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_assisted" valueReference="53" description="energy external loads gave to the plant (assistive phases)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.E_loss" valueReference="54" description="energy dissipated in the components" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.D" valueReference="55" description="geometric displacement per revolution" causality="parameter" variability="fixed">
      <Real unit="m3/rev" start="1.303e-5" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_laminar.enabled" valueReference="56" description="switches on the term of pump_A: laminar leakage K dp across the unit" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_laminar.K" valueReference="57" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="1e-12" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_laminar.q" valueReference="58" description="laminar leakage K dp across the unit (the term&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_speed.enabled" valueReference="59" description="switches on the term of pump_A: speed-dependent leakage C |w| dp across the unit" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_speed.C" valueReference="60" description="leakage per pressure and shaft speed" causality="parameter" variability="tunable">
      <Real unit="m3/(Pa.rad)" start="5e-15" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.leak_speed.q" valueReference="61" description="speed-dependent leakage C |w| dp across the unit (the term&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_viscous.enabled" valueReference="62" description="switches on the term of pump_A: viscous friction torque B w" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_viscous.B" valueReference="63" description="viscous friction coefficient" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" start="0.001" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_A.torque_viscous.T" valueReference="64" description="viscous friction torque B w (the term&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.D" valueReference="65" description="geometric displacement per revolution" causality="parameter" variability="fixed">
      <Real unit="m3/rev" start="9.35e-6" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_laminar.enabled" valueReference="66" description="switches on the term of pump_B: laminar leakage K dp across the unit" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_laminar.K" valueReference="67" description="laminar leakage coefficient" causality="parameter" variability="tunable">
      <Real unit="m3/(s.Pa)" start="1e-12" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_laminar.q" valueReference="68" description="laminar leakage K dp across the unit (the term&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_speed.enabled" valueReference="69" description="switches on the term of pump_B: speed-dependent leakage C |w| dp across the unit" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_speed.C" valueReference="70" description="leakage per pressure and shaft speed" causality="parameter" variability="tunable">
      <Real unit="m3/(Pa.rad)" start="5e-15" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_B.leak_speed.q" valueReference="71" description="speed-dependent leakage C |w| dp across the unit (the term&apos;s own contribution; 0 when it is off)" causality="output" variability="continuous">
      <Real unit="m3/s"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.d_piston" valueReference="72" description="piston diameter" causality="parameter" variability="fixed">
      <Real unit="m" start="0.06" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.d_rod" valueReference="73" description="rod diameter" causality="parameter" variability="fixed">
      <Real unit="m" start="0.03" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.stroke" valueReference="74" description="stroke" causality="parameter" variability="fixed">
      <Real unit="m" start="0.4" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.V_a0" valueReference="75" description="dead volume of chamber A at x = 0 (with its hose)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.0002" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.V_b0" valueReference="76" description="dead volume of chamber B at x = stroke (with its hose)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.0002" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.mass" valueReference="77" description="moving mass of piston, rod and the load carried by it" causality="parameter" variability="fixed">
      <Real unit="kg" start="10.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.x0" valueReference="78" description="initial rod position" causality="parameter" variability="fixed">
      <Real unit="m" start="0.09952306" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.k_stop" valueReference="79" description="end-stop stiffness" causality="parameter" variability="fixed">
      <Real unit="N/m" start="100000000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.d_stop" valueReference="80" description="end-stop damping" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="20000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.d_rod_a" valueReference="81" description="diameter of a second rod through chamber A (0: single-rod cylinder)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.sigma0" valueReference="82" description="bristle stiffness" causality="parameter" variability="fixed">
      <Real unit="N/m" start="300000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.sigma1" valueReference="83" description="bristle damping" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="547.72" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.sigma2" valueReference="84" description="viscous friction" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="10000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.F_c" valueReference="85" description="Coulomb force" causality="parameter" variability="fixed">
      <Real unit="N" start="240.61" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.F_s" valueReference="86" description="static (breakaway) force" causality="parameter" variability="fixed">
      <Real unit="N" start="300.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.v_s" valueReference="87" description="Stribeck velocity" causality="parameter" variability="fixed">
      <Real unit="m/s" start="0.0005" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.x_A" valueReference="88" description="base pivot A, horizontal from the boom pivot O" causality="parameter" variability="fixed">
      <Real unit="m" start="0.17069616"/>
    </ScalarVariable>
    <ScalarVariable name="boom.y_A" valueReference="89" description="base pivot A, vertical from O" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.96806602"/>
    </ScalarVariable>
    <ScalarVariable name="boom.r_B" valueReference="90" description="distance from O to the rod&apos;s pivot B on the boom" causality="parameter" variability="fixed">
      <Real unit="m" start="0.647" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.angle_B" valueReference="91" description="angle of OB from the boom axis" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.L0" valueReference="92" description="pin-to-pin cylinder length at x = 0" causality="parameter" variability="fixed">
      <Real unit="m" start="1.07889627" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.m_boom" valueReference="93" description="boom mass (its first link)" causality="parameter" variability="fixed">
      <Real unit="kg" start="25.11" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.r_boom" valueReference="94" description="distance of the boom&apos;s centre of gravity from O" causality="parameter" variability="fixed">
      <Real unit="m" start="0.693" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.J_boom" valueReference="95" description="the links&apos; inertia about their own centres of gravity" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.m_load" valueReference="96" description="payload at the tip" causality="parameter" variability="fixed">
      <Real unit="kg" start="40.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.r_load" valueReference="97" description="distance of the payload from O" causality="parameter" variability="fixed">
      <Real unit="m" start="1.674" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.angle_boom" valueReference="98" description="angle of the boom&apos;s centre of gravity from the boom axis" causality="parameter" variability="fixed">
      <Real unit="rad" start="-0.0606"/>
    </ScalarVariable>
    <ScalarVariable name="boom.m_2" valueReference="99" description="a second link&apos;s mass" causality="parameter" variability="fixed">
      <Real unit="kg" start="21.4" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.r_2" valueReference="100" description="distance of the second link&apos;s centre of gravity from O" causality="parameter" variability="fixed">
      <Real unit="m" start="0.977" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="boom.angle_2" valueReference="101" description="angle of the second link&apos;s centre of gravity from the boom axis" causality="parameter" variability="fixed">
      <Real unit="rad" start="-0.0203"/>
    </ScalarVariable>
    <ScalarVariable name="boom.angle_load" valueReference="102" description="angle of the payload from the boom axis" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="accumulator.V_gas" valueReference="103" description="gas volume at precharge (the accumulator&apos;s size)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.0007" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="accumulator.p_pre" valueReference="104" description="absolute precharge pressure" causality="parameter" variability="fixed">
      <Real unit="Pa" start="400000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="accumulator.n" valueReference="105" description="polytropic exponent of the gas" causality="parameter" variability="fixed">
      <Real unit="1" start="1.4" min="1.0" max="1.67"/>
    </ScalarVariable>
    <ScalarVariable name="accumulator.margin" valueReference="106" description="fraction of the gas volume left when full" causality="parameter" variability="fixed">
      <Real unit="1" start="0.1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="check_A.p_crack" valueReference="107" description="cracking pressure difference" causality="parameter" variability="fixed">
      <Real unit="Pa" start="250000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="check_A.gain" valueReference="108" description="flow gain above cracking" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="check_B.p_crack" valueReference="109" description="cracking pressure difference" causality="parameter" variability="fixed">
      <Real unit="Pa" start="250000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="check_B.gain" valueReference="110" description="flow gain above cracking" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.p_set" valueReference="111" description="setting (pressure difference)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="3000000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="relief_A.gain" valueReference="112" description="flow gain above the setting" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.p_set" valueReference="113" description="setting (pressure difference)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="3000000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="relief_B.gain" valueReference="114" description="flow gain above the setting" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="2e-9" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.beta_oil" valueReference="115" description="bulk modulus of the oil without air" causality="parameter" variability="fixed">
      <Real unit="Pa" start="466666670.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.X0" valueReference="116" description="free-air volume fraction at p_ref (Nykanen model; 0: constant beta_oil)" causality="parameter" variability="fixed">
      <Real unit="1" start="0.0" min="0.0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.n_air" valueReference="117" description="polytropic exponent of the entrained air" causality="parameter" variability="fixed">
      <Real unit="1" start="1.4" min="1.0" max="1.67"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.p_ref" valueReference="118" description="absolute pressure at which X0 is given" causality="parameter" variability="fixed">
      <Real unit="Pa" start="100000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.density" valueReference="119" description="oil density" causality="parameter" variability="fixed">
      <Real unit="kg/m3" start="870.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.temperature" valueReference="120" description="oil temperature" causality="parameter" variability="fixed">
      <Real unit="K" start="313.15" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.nu_1" valueReference="121" description="kinematic viscosity at T_1 (ASTM D341 through two points)" causality="parameter" variability="fixed">
      <Real unit="m2/s" start="4.6e-5" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.T_1" valueReference="122" description="temperature of nu_1" causality="parameter" variability="fixed">
      <Real unit="K" start="313.15" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.nu_2" valueReference="123" description="kinematic viscosity at T_2" causality="parameter" variability="fixed">
      <Real unit="m2/s" start="6.8e-6" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.T_2" valueReference="124" description="temperature of nu_2" causality="parameter" variability="fixed">
      <Real unit="K" start="373.15" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.rtol" valueReference="125" description="relative tolerance of the embedded integrator, used unless fmi2SetupExperiment defines one" causality="parameter" variability="fixed">
      <Real unit="1" start="1e-6" min="0.0" max="1.0"/>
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
      <Unknown index="59"/>
      <Unknown index="62"/>
      <Unknown index="65"/>
      <Unknown index="69"/>
      <Unknown index="72"/>
    </Outputs>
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
      <Unknown index="59"/>
      <Unknown index="62"/>
      <Unknown index="65"/>
      <Unknown index="69"/>
      <Unknown index="72"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
