<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="PlatformMotion"
  guid="{e266b32b-914e-2bc1-8cc6-e62c75e92b5f}"
  description="Floating-platform motion in a seeded JONSWAP sea (DNV-RP-C205) and the kinematics of a rail on its deck, outputs named like ElektRail&apos;s deck.* inputs"
  version="0.1.0"
  generationTool="elektrail-fmu 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="PlatformMotion"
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
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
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
  <DefaultExperiment startTime="0" stopTime="60" tolerance="1e-6" stepSize="0.1"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="sea.Hs" valueReference="1" description="Significant wave height Hs of the JONSWAP sea (DNV-RP-C205 3.5.5), &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="2.2250738585072014e-308" start="2.5"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="sea.Tp" valueReference="2" description="Spectral peak period Tp, &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="2.2250738585072014e-308" start="8"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="sea.gamma" valueReference="3" description="JONSWAP peak-enhancement factor: 0 = DNV-RP-C205 rule from Tp/sqrt(Hs) (5 / exp(5.75 - 1.15 Tp/sqrt(Hs)) / 1), else 1 &lt;= gamma &lt;= 10 (values in (0, 1) are rejected at exitInitializationMode)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="sea.heading" valueReference="4" description="Wave propagation direction relative to the platform x axis (0: waves travel towards +x; long-crested); within +-1e6 rad, the portable sin/cos&apos;s accurate range, used as given (not reduced)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="sea.seed" valueReference="5" description="RNG seed of the wave phases and frequencies, &gt;= 0 (same seed: bit-identical motion on any machine)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2147483647" start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="sea.n_components" valueReference="6" description="Number of wave components, 1 ... 100000" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="100000" start="200"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="platform.preset" valueReference="7" description="Platform preset, RAO tables from Capytaine BEM databases: 1 barge (40 m x 40 m box, 4 m draft), 2 OC4 DeepCwind semi-submersible (heave Tn 17.3 s), 3 OC3-Hywind spar; see docs/wave-motion.md" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="2"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="rail.x" valueReference="8" description="Rail reference point x in platform axes (forward of the motion reference point)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="rail.y" valueReference="9" description="Rail reference point y in platform axes (to port)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="rail.z" valueReference="10" description="Rail reference point z in platform axes (up, above the motion reference point)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="rail.heading" valueReference="11" description="Rail axis heading on the deck, anticlockwise from platform x, within +-2 pi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="sea.landing_seed" valueReference="12" description="-1 (default): unused, the phases are drawn from sea.seed. S &gt;= 0: the sea of elektrail land --seed S (phases drawn from elektrail_offshore::Seeds::split(S).sea, as the landing draws them; sea.seed is then ignored); ignored when sea.landing_seed_u64 is non-empty" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-1" max="2147483647" start="-1"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="sea.t_start" valueReference="19" description="Sea-state time at the FMU&apos;s startTime, 0 ... 1e6 s: the FMU samples the sea at sea.t_start + (t - startTime), the meaning of elektrail land --t-sea-start (LandingInputs t_sea_start_s, the sea&apos;s time at the landing&apos;s t = 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="sea.landing_seed_u64" valueReference="80" description="Landing seed as a decimal string, 0 ... 18446744073709551615 (the seed column of a campaign&apos;s samples.csv; FMI 2.0 Integers stop at 2147483647): non-empty, it takes precedence over sea.landing_seed and sea.seed and draws the phases from elektrail_offshore::Seeds::split(S).sea; empty (default): sea.landing_seed applies" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="platform.viscous_damping_surge" valueReference="13" description="Additional linear (viscous) damping B_v of surge, added to the BEM radiation damping: [-w^2 (M+A) + i w (B+B_v) + C+K] xi = X; -1 = the preset&apos;s value (docs/wave-motion.md), else &gt;= 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="-1" max="10000000000000" start="-1"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="platform.viscous_damping_sway" valueReference="14" description="Additional linear (viscous) damping B_v of sway; -1 = the preset&apos;s value, else &gt;= 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="-1" max="10000000000000" start="-1"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="platform.viscous_damping_heave" valueReference="15" description="Additional linear (viscous) damping B_v of heave; -1 = the preset&apos;s value, else &gt;= 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="-1" max="10000000000000" start="-1"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="platform.viscous_damping_roll" valueReference="16" description="Additional linear (viscous) damping B_v of roll; -1 = the preset&apos;s value, else &gt;= 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1" max="1000000000000000" start="-1"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="platform.viscous_damping_pitch" valueReference="17" description="Additional linear (viscous) damping B_v of pitch; -1 = the preset&apos;s value, else &gt;= 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1" max="1000000000000000" start="-1"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="platform.viscous_damping_yaw" valueReference="18" description="Additional linear (viscous) damping B_v of yaw; -1 = the preset&apos;s value, else &gt;= 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="-1" max="1000000000000000" start="-1"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="sea.eta" valueReference="20" description="Wave elevation of the undisturbed incident wave at the motion reference point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="platform.surge" valueReference="60" description="Platform surge at the motion reference point (x forward; earth-fixed axes along the platform&apos;s mean axes, origin at the mean position of the motion reference point, the waterline on the centreline for the presets)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="platform.sway" valueReference="61" description="Platform sway at the motion reference point (y to port)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="platform.heave" valueReference="21" description="Platform heave (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="platform.roll" valueReference="22" description="Platform roll, right-handed about x (x forward, y port, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="platform.pitch" valueReference="23" description="Platform pitch, right-handed about y (positive lowers the bow)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="platform.yaw" valueReference="62" description="Platform yaw, right-handed about z (positive turns the bow to port)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="platform.surge_rate" valueReference="63" description="Time derivative of platform.surge" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="platform.sway_rate" valueReference="64" description="Time derivative of platform.sway" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="platform.heave_rate" valueReference="24" description="Platform heave velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="platform.roll_rate" valueReference="65" description="Time derivative of platform.roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="platform.pitch_rate" valueReference="66" description="Time derivative of platform.pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="platform.yaw_rate" valueReference="67" description="Time derivative of platform.yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="platform.surge_acc" valueReference="70" description="Second time derivative of platform.surge (kinematic, gravity excluded)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="platform.sway_acc" valueReference="71" description="Second time derivative of platform.sway (kinematic, gravity excluded)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="platform.heave_acc" valueReference="72" description="Second time derivative of platform.heave (kinematic, gravity excluded)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="platform.roll_acc" valueReference="73" description="Second time derivative of platform.roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="platform.pitch_acc" valueReference="74" description="Second time derivative of platform.pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="platform.yaw_acc" valueReference="75" description="Second time derivative of platform.yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="rail.disp_x" valueReference="30" description="Displacement of the rail reference point, x (mean platform axes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="rail.disp_y" valueReference="31" description="Displacement of the rail reference point, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="rail.disp_z" valueReference="32" description="Displacement of the rail reference point, z (vertical)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="rail.vel_x" valueReference="33" description="Velocity of the rail reference point, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="rail.vel_y" valueReference="34" description="Velocity of the rail reference point, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="rail.vel_z" valueReference="35" description="Velocity of the rail reference point, z (vertical)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="rail.acc_x" valueReference="36" description="Kinematic acceleration of the rail reference point, x (gravity excluded)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="rail.acc_y" valueReference="37" description="Kinematic acceleration of the rail reference point, y (gravity excluded)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="rail.acc_z" valueReference="38" description="Kinematic acceleration of the rail reference point, z (vertical, gravity excluded)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="rail.roll" valueReference="39" description="Rail roll about its own axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="rail.pitch_rate" valueReference="40" description="Time derivative of deck.pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="deck.pitch" valueReference="50" description="Rail inclination: right-handed about the rail lateral axis (x forward, z up); positive lowers the +x end (wave-motion convention). Connect to ElektRail deck.pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="deck.accel_along" valueReference="51" description="Kinematic acceleration of the rail point along the rail, gravity excluded. Connect to ElektRail deck.accel_along" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="deck.accel_lateral" valueReference="52" description="Kinematic acceleration of the rail point across the rail (to port of the rail axis), gravity excluded" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="deck.accel_normal" valueReference="53" description="Kinematic acceleration of the rail point along the rail normal (up), gravity excluded. Connect to ElektRail deck.accel_normal" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
