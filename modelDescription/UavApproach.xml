<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="UavApproach"
  guid="{04b60a93-72f8-16b9-809b-970bde3a56cb}"
  description="AP3-like tethered aircraft on final approach to the ElektRail carriage (elektrail-aircraft: autopilot, wind shear, Dryden turbulence, navigation sensor, initial dispersion; seeded as elektrail land), frame A outputs and the measured track the synchronisation uses"
  version="0.1.0"
  generationTool="elektrail-fmu 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="UavApproach"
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
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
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
  <DefaultExperiment startTime="0" stopTime="10" tolerance="1e-6" stepSize="0.08"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="seed" valueReference="1" description="Landing seed, as elektrail land --seed (default 11): split into the turbulence, navigation-noise and initial-dispersion streams exactly as the landing does (elektrail_offshore::Seeds::split); ignored when seed_u64 is non-empty" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2147483647" start="11"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="seed_u64" valueReference="80" description="Landing seed as a decimal string, 0 ... 18446744073709551615 (the seed column of a campaign&apos;s samples.csv; FMI 2.0 Integers stop at 2147483647): non-empty, it takes precedence over the Integer seed; empty (default): seed applies" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="approach.distance" valueReference="2" description="Initial distance before the capture point, 30 ... 5000 m (landing default 200 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="30" max="5000" start="200"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="wind.w20" valueReference="3" description="Mean wind speed at 20 ft, 0 ... 40 m/s (elektrail land --wind; --headwind H is w20 = |H|, wind.from = 0 or pi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="40" start="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="wind.from" valueReference="4" description="Direction the wind comes from relative to the rail: 0 = headwind, pi/2 = from the left (port)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="wind.turbulence" valueReference="5" description="Dryden turbulence (MIL-HDBK-1797 low altitude), as elektrail land --turbulence" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="wind.sigma_w" valueReference="6" description="Vertical turbulence intensity sigma_w, 0 ... 10 m/s; 0 = 0.1 W20 (the MIL-HDBK-1797 rule, elektrail land without --sigma-w)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="wind.origin_height" valueReference="7" description="Height of frame A&apos;s origin (the mean interface point) above the ground or sea, 0.5 ... 200 m, for the shear profile and the Dryden scales: 10 m on fixed ground (elektrail land without a sea); with a sea set rail.z + interface height (15 + 1 m by default), as the landing does" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.5" max="200" start="10"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="solver.dt_max" valueReference="8" description="The aircraft&apos;s step on the approach, 1e-4 ... 0.1 s (the landing&apos;s coupling.dt_approach_s, 0.08 s): the aircraft steps on the landing&apos;s own grid (elektrail_offshore::Coupling::step_at with the landing.* inputs; 0.02 s once planned, 0.005 s in the window, 0.05 s after it), independent of the communication step; outputs between grid points are interpolated" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="0.1" start="0.08"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="approach.dispersion.x" valueReference="9" description="sigma of the initial along-track offset, 0 ... 250 m (LandingInputs approach.dispersion.x_m; landing default 5 m, assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="250" start="5"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="approach.dispersion.y" valueReference="10" description="sigma of the initial cross-track offset, 0 ... 25 m (approach.dispersion.y_m; default 2 m, assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="25" start="2"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="approach.dispersion.z" valueReference="11" description="sigma of the initial height offset, 0 ... 12.5 m (approach.dispersion.z_m; default 1 m, assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="12.5" start="1"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="approach.dispersion.speed" valueReference="12" description="sigma of the initial airspeed offset, 0 ... 2 m/s (approach.dispersion.speed_m_s; default 1 m/s, assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="approach.dispersion.heading" valueReference="13" description="sigma of the initial heading offset, 0 ... 0.125 rad (approach.dispersion.heading_rad; default 3 deg, assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0" max="0.125" start="0.05235987755982989"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="nav.sigma_pos_h" valueReference="14" description="Navigation noise: sigma of each horizontal position component, 0 ... 10 m (LandingInputs nav.sigma_pos_h_m; default 0.02 m, assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.02"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="nav.sigma_pos_v" valueReference="15" description="Navigation noise: sigma of the vertical position, 0 ... 10 m (nav.sigma_pos_v_m; default 0.03 m, assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.03"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="nav.sigma_vel" valueReference="16" description="Navigation noise: sigma of each velocity component, 0 ... 10 m/s (nav.sigma_vel_m_s; default 0.05 m/s, assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="nav.latency" valueReference="17" description="Navigation latency from sampling to availability, 0 ... 2 s (nav.latency_s; default 0.05 s, assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="2" start="0.05"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="nav.rate" valueReference="18" description="Navigation sampling rate, 1 ... 1000 Hz (nav.rate_hz; default 20 Hz, assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="1" max="1000" start="20"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="nav.sigma_yaw" valueReference="19" description="Navigation noise: sigma of the measured heading, 0 ... 1 rad (nav.sigma_yaw_rad; default 0.0087 rad = 0.5 deg, assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0" max="1" start="0.0087"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="tether.force_x" valueReference="20" description="External (tether) force on the aircraft, frame A x, held over the communication step" causality="input" variability="continuous">
      <Real unit="N" min="-500000" max="500000" start="0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="tether.force_y" valueReference="21" description="External (tether) force on the aircraft, frame A y (port)" causality="input" variability="continuous">
      <Real unit="N" min="-500000" max="500000" start="0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="tether.force_z" valueReference="22" description="External (tether) force on the aircraft, frame A z (up)" causality="input" variability="continuous">
      <Real unit="N" min="-500000" max="500000" start="0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="wave_off" valueReference="23" description="Go around: once true at the start of a communication step, the autopilot leaves the approach from its next grid point and climbs holding the airspeed (latched; the landing commands it when the window closes without capture)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="landing.planned" valueReference="24" description="The landing&apos;s step schedule: the release has been planned (steps of 0.02 s from the next grid point). Connect from ElektRail landing.planned; unconnected, the aircraft keeps the approach step solver.dt_max" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="landing.fine_from" valueReference="25" description="The landing&apos;s step schedule: master time of the first fine (0.005 s) step, 1e300 = not yet known. Connect from ElektRail landing.fine_from" causality="input" variability="continuous">
      <Real unit="s" min="-1000000000" max="1e300" start="1e300"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="landing.window_end" valueReference="26" description="The landing&apos;s step schedule: master time the synchronisation window ends (0.05 s steps after it), 1e300 = not yet known. Connect from ElektRail landing.window_end" causality="input" variability="continuous">
      <Real unit="s" min="-1000000000" max="1e300" start="1e300"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="uav.x" valueReference="40" description="Aircraft position, frame A x (negative before the capture point)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="uav.y" valueReference="41" description="Aircraft position, frame A y (port)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="uav.z" valueReference="42" description="Aircraft position, frame A z (up, 0 = the mean interface point)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="uav.vx" valueReference="43" description="Aircraft ground velocity, frame A x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="uav.vy" valueReference="44" description="Aircraft ground velocity, frame A y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="uav.vz" valueReference="45" description="Aircraft ground velocity, frame A z (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="uav.roll" valueReference="46" description="Roll attitude (&gt; 0 right wing down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="uav.pitch" valueReference="47" description="Pitch attitude (&gt; 0 nose up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="uav.yaw" valueReference="48" description="Yaw (&gt; 0 nose left of +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="uav.airspeed" valueReference="49" description="True airspeed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="uav.alpha" valueReference="50" description="Angle of attack" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="uav.mode" valueReference="51" description="Autopilot mode: 1 approach, 2 flare, 3 wave-off, 4 climb-out" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="nav.valid" valueReference="60" description="A navigation measurement is available (false until the first one has passed the latency)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="nav.x" valueReference="61" description="Measured position, frame A x: the latest available measurement extrapolated over its age with its velocity (as the landing&apos;s synchronisation uses it); 0 while nav.valid is false" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="nav.y" valueReference="62" description="Measured position, frame A y (extrapolated)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="nav.z" valueReference="63" description="Measured position, frame A z (extrapolated)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="nav.vx" valueReference="64" description="Measured ground velocity, frame A x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="nav.vy" valueReference="65" description="Measured ground velocity, frame A y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="nav.vz" valueReference="66" description="Measured ground velocity, frame A z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="nav.yaw" valueReference="68" description="Measured heading of the latest available measurement (true yaw + noise nav.sigma_yaw, not extrapolated; as the landing&apos;s yaw actuator uses it); 0 while nav.valid is false" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="nav.t_sample" valueReference="67" description="Time the latest available measurement was taken (master time)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="wind.headwind" valueReference="70" description="Headwind at frame A&apos;s origin (the mean interface point): minus the air velocity&apos;s x. Connect to ElektRail wind.headwind" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="wind.u_x" valueReference="71" description="Air velocity at the aircraft, frame A x (mean + turbulence + gust)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="wind.u_y" valueReference="72" description="Air velocity at the aircraft, frame A y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="wind.u_z" valueReference="73" description="Air velocity at the aircraft, frame A z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
