<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="ElektRail"
  guid="{a1188bcc-a713-de1b-c1b9-fef312c5118f}"
  description="ElektRail carriage with bungee launch-and-landing boosters (Mueller et al., Energies 2022, 15, 2502): one landing or take-off on the rail, phases switched at events located inside each step"
  version="0.1.0"
  generationTool="elektrail-fmu 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="ElektRail"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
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
    <Unit name="m2">
      <BaseUnit m="2"/>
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
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Model events (phase changes, events located inside fmi2DoStep)"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Calls that return fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal (always logged)"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2.5" tolerance="1e-10" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="m_uav" valueReference="1" description="UAV mass (Table 5), 1 ... 1e4 (range assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1" max="10000" start="317"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="m_c" valueReference="2" description="Carriage mass (Table 5), 1 ... 1e4 (range assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1" max="10000" start="550"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="m_bt" valueReference="3" description="Bungee trolley mass (Table 5), 1 ... 1e4 (range assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1" max="10000" start="40"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="A_c" valueReference="4" description="Cross-sectional area of the carriage (Table 5), 0 ... 1e3 (upper bound assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="0" max="1000" start="1.53"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="A_uav" valueReference="5" description="Aerodynamic surface of the wing (Table 5), 0 ... 1e3 (upper bound assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="0" max="1000" start="14.4"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="C_d_c" valueReference="6" description="Drag coefficient of the carriage (Table 5), 0 ... 10" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="10" start="0.82"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="C_d_uav" valueReference="7" description="Drag coefficient of the UAV with high-lift system (Table 5), 0 ... 10" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="10" start="0.15"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="C_l_uav" valueReference="8" description="Lift coefficient of the UAV with high-lift system (Table 5), 0 ... 10" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="10" start="1.5"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="d" valueReference="9" description="Vertical offset between bungee trolley and pulleys (Table 5), &gt; 0, &lt;= 10" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="2.2250738585072014e-308" max="10" start="0.25"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="mu" valueReference="10" description="Rolling friction coefficient (Table 5), 0 ... 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.1"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="rho_air" valueReference="11" description="Air density (Table 5), &gt; 0, &lt;= 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="2.2250738585072014e-308" max="2" start="1.225"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="F_m" valueReference="12" description="Electric motor forwards force (Table 4), 0 ... 1e5 (upper bound assumed). With rail.x_br_i = 0 the automatic rail sizing runs both acceleration phases: F_m + T too weak to reach v_sync fails at exitInitializationMode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" max="100000" start="4000"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="T" valueReference="13" description="UAV thrust force during take-off (Table 4), 0 ... 1e5 (upper bound assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" max="100000" start="750"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="F_br" valueReference="14" description="Motor braking force (Table 4), 0 ... 1e5 (upper bound assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" max="100000" start="4000"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="g" valueReference="15" description="Gravitational acceleration (assumed 9.81: the paper&apos;s 5 g = 49.05 m/s2), &gt; 0, &lt;= 30" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="2.2250738585072014e-308" max="30" start="9.81"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="bls_acc.b0" valueReference="16" description="Acceleration BLLS: relaxed cord length (Table 6), 0.1 ... 100 (lower bound assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="100" start="5"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="bls_acc.n_bl" valueReference="17" description="Acceleration BLLS: BLLSs in parallel (Table 6), 1 ... 1000" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="2"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="bls_acc.n_e" valueReference="18" description="Acceleration BLLS: cords per BLLS (Table 6), 1 ... 1000" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="23"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="bls_dec.b0" valueReference="19" description="Deceleration BLLS: relaxed cord length (Table 7), 0.1 ... 100 (lower bound assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="100" start="5.5"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="bls_dec.n_bl" valueReference="20" description="Deceleration BLLS: BLLSs in parallel (Table 7), 1 ... 1000" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="2"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="bls_dec.n_e" valueReference="21" description="Deceleration BLLS: cords per BLLS (Table 7), 1 ... 1000" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="15"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="e_i" valueReference="22" description="Initial cord elongation, fraction of b0 (Tables 8, 10), &gt; 0 and &lt;= e_max (cross-parameter rule, checked at exitInitializationMode)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="2.2250738585072014e-308" max="1" start="0.8"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="v_sync" valueReference="23" description="Target (take-off/landing) speed (section 2.2), &gt; 0, &lt;= 200" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="2.2250738585072014e-308" max="200" start="25"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="t_sync" valueReference="24" description="Landing synchronisation window (section 2.2), 0 ... 60" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="60" start="0.2"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="a_max_uav" valueReference="25" description="UAV acceleration limit for limits.exceeded, 5 g (section 2.2), &gt; 0, &lt;= 1e3 (upper bound assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="2.2250738585072014e-308" max="1000" start="49.05"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="a_max_carriage" valueReference="26" description="Carriage acceleration limit for limits.exceeded without UAV, 10 g (section 2.2), &gt; 0, &lt;= 1e3 (upper bound assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="2.2250738585072014e-308" max="1000" start="98.1"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="e_max" valueReference="27" description="Largest cord elongation where the eq. 2 polynomials are trusted (assumed), &gt; 0, &lt;= 1, and &gt;= e_i (cross-parameter rule)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="2.2250738585072014e-308" max="1" start="1"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="eom_form" valueReference="28" description="1: eqs. 8-10 consistent force balance, 2: eqs. 15-19 as printed" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="operation" valueReference="29" description="1: landing, 2: take-off (fixed schedules from startTime), 3: offshore landing mode (the synchronisation and capture of elektrail land over the uav.*, nav.* and platform.* inputs; see landing.*)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="rail.x_br_i" valueReference="30" description="Rail position of the waiting deceleration trolley: 0 = automatic (both operations fit on fixed ground), else &gt; x0 = bls_acc.b0 (1 - e_i), the carriage start (eqs. 20, 23; cross-parameter rule, checked at exitInitializationMode)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="solver.rtol" valueReference="31" description="Relative and absolute tolerance of the internal integrator, 1e-12 ... 1e-3 (the floor is where the integrator completes every tested run); fmi2SetupExperiment&apos;s tolerance, when defined, sets it (clamped to this range)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-12" max="0.001" start="1e-10"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="deck.pitch" valueReference="40" description="Rail inclination: right-handed about the rail lateral axis (x forward, z up); positive lowers the +x end (wave-motion convention)" causality="input" variability="continuous">
      <Real unit="rad" min="-1.5707963267948966" max="1.5707963267948966" start="0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="deck.accel_along" valueReference="41" description="Kinematic acceleration of the rail point along the rail, gravity excluded" causality="input" variability="continuous">
      <Real unit="m/s2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="deck.accel_normal" valueReference="42" description="Kinematic acceleration of the rail point along the rail normal (up), gravity excluded" causality="input" variability="continuous">
      <Real unit="m/s2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="wind.headwind" valueReference="43" description="Headwind added to the carriage speed for drag and lift" causality="input" variability="continuous">
      <Real unit="m/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="motor.external" valueReference="44" description="true: the motor force is motor.force_cmd instead of the built-in schedule" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="motor.force_cmd" valueReference="45" description="Commanded motor force along x, clamped to [-F_br, F_m]" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="carriage.x" valueReference="60" description="Carriage rail position (eqs. 20, 24)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="carriage.v" valueReference="61" description="Carriage velocity along the rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="carriage.a" valueReference="62" description="Carriage acceleration along the rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="trolley.x_bl" valueReference="63" description="Coupled trolley position in BLLS coordinates, 0 when none" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="cord.strain" valueReference="64" description="Cord elongation x_e/b0 of the coupled BLLS (eq. 1), 0 when none" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="cord.force" valueReference="65" description="Total cord force F_e (eq. 3), 0 when no trolley is coupled" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="motor.force" valueReference="66" description="Motor force along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="phase" valueReference="67" description="1 BLLS acceleration, 2 motor acceleration, 3 synchronisation, 4 cruise, 5 BLLS deceleration, 6 stopped, 7 failed; 0 in the landing mode (operation = 3) until the release" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="uav.attached" valueReference="68" description="UAV on the carriage" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="limits.exceeded" valueReference="69" description="Latched: |carriage.a| exceeded a_max_uav (UAV on) or a_max_carriage (UAV off), from t0 on" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="carriage.peak_accel" valueReference="70" description="Largest |carriage.a| so far, from |a(t0)| at initialisation" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="impact.energy" valueReference="71" description="Energy absorbed by the trolley shock absorber at impact (plastic impact, assumed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="rail.x_br_i_used" valueReference="72" description="Deceleration trolley position in use: rail.x_br_i, or the automatic position if rail.x_br_i = 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="uav.x" valueReference="100" description="Landing mode: aircraft position, frame A x (UavApproach uav.x)" causality="input" variability="continuous">
      <Real unit="m" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="uav.y" valueReference="101" description="Landing mode: aircraft position, frame A y (UavApproach uav.y)" causality="input" variability="continuous">
      <Real unit="m" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="uav.z" valueReference="102" description="Landing mode: aircraft position, frame A z (UavApproach uav.z)" causality="input" variability="continuous">
      <Real unit="m" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="uav.vx" valueReference="103" description="Landing mode: aircraft ground velocity, frame A x (UavApproach uav.vx)" causality="input" variability="continuous">
      <Real unit="m/s" min="-300" max="300" start="0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="uav.vy" valueReference="104" description="Landing mode: aircraft ground velocity, frame A y (UavApproach uav.vy)" causality="input" variability="continuous">
      <Real unit="m/s" min="-300" max="300" start="0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="uav.vz" valueReference="105" description="Landing mode: aircraft ground velocity, frame A z (UavApproach uav.vz)" causality="input" variability="continuous">
      <Real unit="m/s" min="-300" max="300" start="0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="uav.roll" valueReference="106" description="Landing mode: aircraft roll (UavApproach uav.roll)" causality="input" variability="continuous">
      <Real unit="rad" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="uav.pitch" valueReference="107" description="Landing mode: aircraft pitch (UavApproach uav.pitch)" causality="input" variability="continuous">
      <Real unit="rad" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="uav.yaw" valueReference="108" description="Landing mode: aircraft yaw (UavApproach uav.yaw)" causality="input" variability="continuous">
      <Real unit="rad" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="nav.valid" valueReference="109" description="Landing mode: a navigation measurement is available (UavApproach nav.valid)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="nav.x" valueReference="110" description="Landing mode: measured position extrapolated over its age, frame A x (UavApproach nav.x)" causality="input" variability="continuous">
      <Real unit="m" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="nav.y" valueReference="111" description="Landing mode: measured position, frame A y (UavApproach nav.y)" causality="input" variability="continuous">
      <Real unit="m" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="nav.z" valueReference="112" description="Landing mode: measured position, frame A z (UavApproach nav.z)" causality="input" variability="continuous">
      <Real unit="m" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="nav.vx" valueReference="113" description="Landing mode: measured ground velocity, frame A x (UavApproach nav.vx)" causality="input" variability="continuous">
      <Real unit="m/s" min="-300" max="300" start="0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="nav.vy" valueReference="114" description="Landing mode: measured ground velocity, frame A y (UavApproach nav.vy)" causality="input" variability="continuous">
      <Real unit="m/s" min="-300" max="300" start="0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="nav.vz" valueReference="115" description="Landing mode: measured ground velocity, frame A z (UavApproach nav.vz)" causality="input" variability="continuous">
      <Real unit="m/s" min="-300" max="300" start="0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="nav.yaw" valueReference="116" description="Landing mode: measured heading for the interface&apos;s yaw actuator (UavApproach nav.yaw)" causality="input" variability="continuous">
      <Real unit="rad" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="nav.t_sample" valueReference="117" description="Landing mode: time the measurement was taken, master time (UavApproach nav.t_sample): after a capture only samples up to the capture are used, as in elektrail land" causality="input" variability="continuous">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="platform.surge" valueReference="120" description="Landing mode: platform surge at the motion reference point (PlatformMotion platform.surge; wave_motion RigidMotion disp[0])" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="platform.sway" valueReference="121" description="Landing mode: platform sway (to port)" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="platform.heave" valueReference="122" description="Landing mode: platform heave (up)" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="platform.roll" valueReference="123" description="Landing mode: platform roll, right-handed about x" causality="input" variability="continuous">
      <Real unit="rad" min="-1.5707963267948966" max="1.5707963267948966" start="0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="platform.pitch" valueReference="124" description="Landing mode: platform pitch, right-handed about y (positive lowers the bow)" causality="input" variability="continuous">
      <Real unit="rad" min="-1.5707963267948966" max="1.5707963267948966" start="0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="platform.yaw" valueReference="125" description="Landing mode: platform yaw, right-handed about z" causality="input" variability="continuous">
      <Real unit="rad" min="-1.5707963267948966" max="1.5707963267948966" start="0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="platform.surge_rate" valueReference="126" description="Landing mode: platform surge velocity" causality="input" variability="continuous">
      <Real unit="m/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="platform.sway_rate" valueReference="127" description="Landing mode: platform sway velocity" causality="input" variability="continuous">
      <Real unit="m/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="platform.heave_rate" valueReference="128" description="Landing mode: platform heave velocity" causality="input" variability="continuous">
      <Real unit="m/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="platform.roll_rate" valueReference="129" description="Landing mode: platform roll rate" causality="input" variability="continuous">
      <Real unit="rad/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="platform.pitch_rate" valueReference="130" description="Landing mode: platform pitch rate" causality="input" variability="continuous">
      <Real unit="rad/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="platform.yaw_rate" valueReference="131" description="Landing mode: platform yaw rate" causality="input" variability="continuous">
      <Real unit="rad/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="platform.surge_acc" valueReference="132" description="Landing mode: platform surge acceleration (kinematic)" causality="input" variability="continuous">
      <Real unit="m/s2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="platform.sway_acc" valueReference="133" description="Landing mode: platform sway acceleration" causality="input" variability="continuous">
      <Real unit="m/s2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="platform.heave_acc" valueReference="134" description="Landing mode: platform heave acceleration (kinematic, gravity excluded)" causality="input" variability="continuous">
      <Real unit="m/s2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="platform.roll_acc" valueReference="135" description="Landing mode: platform roll acceleration" causality="input" variability="continuous">
      <Real unit="rad/s2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="platform.pitch_acc" valueReference="136" description="Landing mode: platform pitch acceleration" causality="input" variability="continuous">
      <Real unit="rad/s2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="platform.yaw_acc" valueReference="137" description="Landing mode: platform yaw acceleration" causality="input" variability="continuous">
      <Real unit="rad/s2" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="wind.w20" valueReference="140" description="Landing mode: mean wind at 20 ft, 0 ... 40 m/s, as UavApproach wind.w20 (for the shear between frame A&apos;s origin, where wind.headwind is given, and the moving interface)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="40" start="0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="wind.from" valueReference="141" description="Landing mode: direction the wind comes from, as UavApproach wind.from" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="wind.origin_height" valueReference="142" description="Landing mode: height of frame A&apos;s origin above the sea or ground, 0.5 ... 200 m, as UavApproach wind.origin_height (rail.z + 1 m interface height with a sea)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.5" max="200" start="10"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="rail.x" valueReference="143" description="Landing mode: rail reference point x in platform axes, as PlatformMotion rail.x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="rail.y" valueReference="144" description="Landing mode: rail reference point y in platform axes, as PlatformMotion rail.y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="rail.z" valueReference="145" description="Landing mode: rail reference point z in platform axes, as PlatformMotion rail.z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="rail.heading" valueReference="146" description="Landing mode: rail axis heading on the deck, as PlatformMotion rail.heading (within +-2 pi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="landing.result" valueReference="160" description="Landing mode: 0 running, 1 success, 2 failed (the record&apos;s result once the carriage has stopped or the landing has ended)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="landing.first_failed" valueReference="161" description="Landing mode: the record&apos;s first_failed: 0 none (or running), 1 dx_m, 2 dy_m, 3 dvx_m_s, 4 sink_rate_m_s, 5 dz_m, 6 dyaw_rad, 7 dpitch_rad, 8 droll_rad, 9 stop_x_m, 10 uav_accel_m_s2, 11 carriage_accel_m_s2, 12 cord_strain, 13 never_synchronised, 14 stroke_unreachable, 15 time_limit" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="landing.capture_time" valueReference="162" description="Landing mode: capture time, master time; -1 while none" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="landing.stop_x" valueReference="163" description="Landing mode: the carriage&apos;s rail position (its stop once landing.result &gt; 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="wave_off" valueReference="164" description="Landing mode: the window closed without a capture (latched). Connect to UavApproach wave_off" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="landing.planned" valueReference="165" description="Landing mode: the release has been planned (the landing&apos;s step schedule, elektrail_offshore::StepSchedule). Connect to UavApproach landing.planned" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="landing.fine_from" valueReference="166" description="Landing mode: master time from which the landing steps finely (coupling.dt_window_s; the step schedule), 1e300 while not yet known. Connect to UavApproach landing.fine_from" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="landing.window_end" valueReference="167" description="Landing mode: master time the synchronisation window ends (the step schedule), 1e300 while not yet known. Connect to UavApproach landing.window_end" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="landing.margin.dx_m" valueReference="170" description="Landing mode: margin (tolerance - |value|)/tolerance of dx_m at the capture (or a wave-off&apos;s first failure), as the record; -1e300 (the record&apos;s -inf) while the window has not opened" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="landing.margin.dy_m" valueReference="171" description="Landing mode: margin of dy_m, as the record" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="landing.margin.dvx_m_s" valueReference="172" description="Landing mode: margin of dvx_m_s, as the record" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="landing.margin.sink_rate_m_s" valueReference="173" description="Landing mode: margin of sink_rate_m_s, as the record" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="landing.margin.dz_m" valueReference="174" description="Landing mode: margin of dz_m, as the record" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="landing.margin.dyaw_rad" valueReference="175" description="Landing mode: margin of dyaw_rad, as the record" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="landing.margin.dpitch_rad" valueReference="176" description="Landing mode: margin of dpitch_rad, as the record" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="landing.margin.droll_rad" valueReference="177" description="Landing mode: margin of droll_rad, as the record" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="landing.margin.stop_x_m" valueReference="178" description="Landing mode: margin of the stop within the rail, as the record" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="landing.margin.uav_accel_m_s2" valueReference="179" description="Landing mode: margin of the peak UAV acceleration, as the record" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="landing.margin.carriage_accel_m_s2" valueReference="180" description="Landing mode: margin of the peak carriage acceleration, as the record" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="landing.margin.cord_strain" valueReference="181" description="Landing mode: margin of the peak cord strain, as the record" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies="32 33 34 35 36 37"/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies="36 37"/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
