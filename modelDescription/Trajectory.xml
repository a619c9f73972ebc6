<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table in trajectory-fmu/src/vars.rs by `cargo xtask fmu`. Do not edit. -->
<fmiModelDescription fmiVersion="2.0" modelName="Trajectory" guid="{d9087029-2e84-390b-b6dc-5f2d64d46e50}" description="Vehicle truth for DualAxisINS: at rest, the Wuhan-Kaifeng field-test route, the ship, or a CSV file; GNSS-like fixes" generationTool="drins-trajectory-fmu 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Trajectory" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="deg">
      <BaseUnit rad="1" factor="1.7453292519943295e-2"/>
      <DisplayUnit name="rad" factor="1.7453292519943295e-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="km" factor="0.001"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
      <DisplayUnit name="kn" factor="1.9438444924406046"/>
    </Unit>
    <Unit name="h">
      <BaseUnit s="1" factor="3600"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error (always logged)"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logEvents" description="Position fixes, resets, initialization"/>
    <Category name="logCalls" description="Every FMI call (verbose)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="3600" stepSize="1"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="truth.latitude" valueReference="0" description="True geodetic latitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="truth.longitude" valueReference="1" description="True longitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="truth.height" valueReference="2" description="True height above the WGS-84 ellipsoid" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="truth.v_east" valueReference="3" description="True ground velocity, east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="truth.v_north" valueReference="4" description="True ground velocity, north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="truth.v_up" valueReference="5" description="True ground velocity, up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="truth.roll" valueReference="6" description="True roll (right side down positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="truth.pitch" valueReference="7" description="True pitch (nose up positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="truth.heading" valueReference="8" description="True heading clockwise from north, unwrapped (continuous across north)" causality="output" variability="continuous" initial="calculated">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="fix.latitude" valueReference="10" description="GNSS-like fix, latitude (truth + gnss.noise; valid while fix.valid)" causality="output" variability="continuous" initial="calculated">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="fix.longitude" valueReference="11" description="GNSS-like fix, longitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="fix.valid" valueReference="12" description="true for one step at the first communication point at or after gnss.t1 and gnss.t2, after at least one step false (a fix due while it is true is raised one step later), else false" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="trajectory.kind" valueReference="100" description="Trajectory: stationary = 0, wuhan_kaifeng = 1, ship = 2, csv = 3" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="trajectory.file" valueReference="101" description="CSV truth file for trajectory.kind = 3 (columns time_s, latitude_deg, longitude_deg, height_m, v_east_mps, v_north_mps, v_up_mps, roll_deg, pitch_deg, heading_deg); a relative path is looked up in the resources directory, then the working directory" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="trajectory.seed" valueReference="102" description="Seed of the route's waypoints and of the GNSS fix noise" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" start="1"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="trajectory.duration" valueReference="103" description="Length of the named route (kinds 1, 2): a shorter Wuhan-Kaifeng run covers that fraction of the way; 0 = 133 h (land) or 72 h (ship)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="h" min="0" max="10000" start="0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="stationary.latitude" valueReference="104" description="Latitude at rest (kind 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg" min="-89.5" max="89.5" start="30.3947"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="stationary.longitude" valueReference="105" description="Longitude at rest (kind 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg" min="-180" max="360" start="114.3494"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="stationary.height" valueReference="106" description="Height at rest (kind 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000" max="20000" start="25"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="stationary.heading" valueReference="107" description="Heading at rest (kind 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg" min="-360" max="360" start="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="gnss.t1" valueReference="108" description="First GNSS fix (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="h" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="gnss.t2" valueReference="109" description="Second GNSS fix (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="h" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="gnss.noise" valueReference="110" description="GNSS fix noise, 1 sigma north and east" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="100000" start="3"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="status" valueReference="990" description="Health of the instance, readable in every state (Error included): 0 ok, 1 a call returned a warning since instantiation or reset (the last one in status.message), 2 a call failed and the instance is in Error (why in status.message)" causality="output" variability="discrete" initial="calculated">
      <Integer min="0" max="2"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="status.message" valueReference="991" description="The message of the call that put the instance in Error (status 2), else of the last warning (status 1), else empty" causality="output" variability="discrete" initial="calculated">
      <String/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="local.x" valueReference="20" description="Position x in the local frame of truth.frame (local_ned: north; local_enu and geodetic: east) from origin.* (geodetic: from the start point)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="local.y" valueReference="21" description="Position y (local_ned: east; local_enu and geodetic: north)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="local.z" valueReference="22" description="Position z (local_ned: down; local_enu and geodetic: up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="local.roll" valueReference="23" description="Roll, Z-Y-X Euler (NED: FRD body; ENU: FLU body)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="local.pitch" valueReference="24" description="Pitch (NED, FRD: nose up positive; ENU, FLU: nose down positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="local.yaw" valueReference="25" description="Yaw (NED: clockwise from north; ENU: counter-clockwise from east), unwrapped like truth.heading" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="local.vx" valueReference="26" description="Velocity along local x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="local.vy" valueReference="27" description="Velocity along local y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="local.vz" valueReference="28" description="Velocity along local z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="truth.frame" valueReference="150" description="Frame of the local.* outputs (geodetic: ENU at the start point); the truth.* outputs are geodetic in every frame: geodetic = 0, local_ned = 1, local_enu = 2" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="origin.latitude" valueReference="151" description="Geodetic latitude of the origin of the local frame (local_ned, local_enu)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg" min="-89.5" max="89.5" start="0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="origin.longitude" valueReference="152" description="Longitude of the origin of the local frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg" min="-180" max="180" start="0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="origin.height" valueReference="153" description="Height of the origin above the WGS-84 ellipsoid (local z = 0 there)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
