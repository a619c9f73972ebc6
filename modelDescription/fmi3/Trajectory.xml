<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table in trajectory-fmu/src/vars.rs by `cargo xtask fmu`. Do not edit. -->
<fmiModelDescription fmiVersion="3.0" modelName="Trajectory" instantiationToken="{9fe61544-a530-f79b-4f7a-731889f716ea}" description="Vehicle truth for DualAxisINS: at rest, the Wuhan-Kaifeng field-test route, the ship, or a CSV file; GNSS-like fixes" generationTool="drins-trajectory-fmu 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Trajectory" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true" providesEvaluateDiscreteStates="false"/>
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
    <Category name="logStatusError" description="Calls that return fmi3Error or fmi3Fatal"/>
    <Category name="logStatusWarning" description="Calls that return fmi3Warning"/>
    <Category name="logEvents" description="Position fixes, resets, initialization"/>
    <Category name="logCalls" description="Every FMI call (verbose)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="3600" stepSize="1"/>
  <ModelVariables>
    <Float64 name="time" valueReference="1000" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="truth.latitude" valueReference="0" description="True geodetic latitude" causality="output" variability="continuous" initial="calculated" unit="deg"/>
    <Float64 name="truth.longitude" valueReference="1" description="True longitude" causality="output" variability="continuous" initial="calculated" unit="deg"/>
    <Float64 name="truth.height" valueReference="2" description="True height above the WGS-84 ellipsoid" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="truth.v_east" valueReference="3" description="True ground velocity, east" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="truth.v_north" valueReference="4" description="True ground velocity, north" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="truth.v_up" valueReference="5" description="True ground velocity, up" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="truth.roll" valueReference="6" description="True roll (right side down positive)" causality="output" variability="continuous" initial="calculated" unit="deg"/>
    <Float64 name="truth.pitch" valueReference="7" description="True pitch (nose up positive)" causality="output" variability="continuous" initial="calculated" unit="deg"/>
    <Float64 name="truth.heading" valueReference="8" description="True heading clockwise from north, unwrapped (continuous across north)" causality="output" variability="continuous" initial="calculated" unit="deg"/>
    <Float64 name="fix.latitude" valueReference="10" description="GNSS-like fix, latitude (truth + gnss.noise; valid while fix.valid)" causality="output" variability="continuous" initial="calculated" unit="deg"/>
    <Float64 name="fix.longitude" valueReference="11" description="GNSS-like fix, longitude" causality="output" variability="continuous" initial="calculated" unit="deg"/>
    <Boolean name="fix.valid" valueReference="12" description="true for one step at the first communication point at or after gnss.t1 and gnss.t2, after at least one step false (a fix due while it is true is raised one step later), else false" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="trajectory.kind" valueReference="100" description="Trajectory: stationary = 0, wuhan_kaifeng = 1, ship = 2, csv = 3" causality="parameter" variability="fixed" initial="exact" min="0" max="3" start="0"/>
    <String name="trajectory.file" valueReference="101" description="CSV truth file for trajectory.kind = 3 (columns time_s, latitude_deg, longitude_deg, height_m, v_east_mps, v_north_mps, v_up_mps, roll_deg, pitch_deg, heading_deg); a relative path is looked up in the resources directory, then the working directory" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Int32 name="trajectory.seed" valueReference="102" description="Seed of the route's waypoints and of the GNSS fix noise" causality="parameter" variability="fixed" initial="exact" min="0" start="1"/>
    <Float64 name="trajectory.duration" valueReference="103" description="Length of the named route (kinds 1, 2): a shorter Wuhan-Kaifeng run covers that fraction of the way; 0 = 133 h (land) or 72 h (ship)" causality="parameter" variability="fixed" initial="exact" unit="h" min="0" max="10000" start="0"/>
    <Float64 name="stationary.latitude" valueReference="104" description="Latitude at rest (kind 0)" causality="parameter" variability="fixed" initial="exact" unit="deg" min="-89.5" max="89.5" start="30.3947"/>
    <Float64 name="stationary.longitude" valueReference="105" description="Longitude at rest (kind 0)" causality="parameter" variability="fixed" initial="exact" unit="deg" min="-180" max="360" start="114.3494"/>
    <Float64 name="stationary.height" valueReference="106" description="Height at rest (kind 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000" max="20000" start="25"/>
    <Float64 name="stationary.heading" valueReference="107" description="Heading at rest (kind 0)" causality="parameter" variability="fixed" initial="exact" unit="deg" min="-360" max="360" start="0"/>
    <Float64 name="gnss.t1" valueReference="108" description="First GNSS fix (0 = none)" causality="parameter" variability="fixed" initial="exact" unit="h" min="0" start="0"/>
    <Float64 name="gnss.t2" valueReference="109" description="Second GNSS fix (0 = none)" causality="parameter" variability="fixed" initial="exact" unit="h" min="0" start="0"/>
    <Float64 name="gnss.noise" valueReference="110" description="GNSS fix noise, 1 sigma north and east" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" max="100000" start="3"/>
    <Int32 name="status" valueReference="990" description="Health of the instance, readable in every state (Error included): 0 ok, 1 a call returned a warning since instantiation or reset (the last one in status.message), 2 a call failed and the instance is in Error (why in status.message)" causality="output" variability="discrete" initial="calculated" min="0" max="2"/>
    <String name="status.message" valueReference="991" description="The message of the call that put the instance in Error (status 2), else of the last warning (status 1), else empty" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="local.x" valueReference="20" description="Position x in the local frame of truth.frame (local_ned: north; local_enu and geodetic: east) from origin.* (geodetic: from the start point)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="local.y" valueReference="21" description="Position y (local_ned: east; local_enu and geodetic: north)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="local.z" valueReference="22" description="Position z (local_ned: down; local_enu and geodetic: up)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="local.roll" valueReference="23" description="Roll, Z-Y-X Euler (NED: FRD body; ENU: FLU body)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="local.pitch" valueReference="24" description="Pitch (NED, FRD: nose up positive; ENU, FLU: nose down positive)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="local.yaw" valueReference="25" description="Yaw (NED: clockwise from north; ENU: counter-clockwise from east), unwrapped like truth.heading" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="local.vx" valueReference="26" description="Velocity along local x" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="local.vy" valueReference="27" description="Velocity along local y" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="local.vz" valueReference="28" description="Velocity along local z" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Int32 name="truth.frame" valueReference="150" description="Frame of the local.* outputs (geodetic: ENU at the start point); the truth.* outputs are geodetic in every frame: geodetic = 0, local_ned = 1, local_enu = 2" causality="parameter" variability="fixed" initial="exact" min="0" max="2" start="0"/>
    <Float64 name="origin.latitude" valueReference="151" description="Geodetic latitude of the origin of the local frame (local_ned, local_enu)" causality="parameter" variability="fixed" initial="exact" unit="deg" min="-89.5" max="89.5" start="0"/>
    <Float64 name="origin.longitude" valueReference="152" description="Longitude of the origin of the local frame" causality="parameter" variability="fixed" initial="exact" unit="deg" min="-180" max="180" start="0"/>
    <Float64 name="origin.height" valueReference="153" description="Height of the origin above the WGS-84 ellipsoid (local z = 0 there)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100000" max="100000" start="0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies=""/>
    <Output valueReference="1" dependencies=""/>
    <Output valueReference="2" dependencies=""/>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="11" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="990" dependencies=""/>
    <Output valueReference="991" dependencies=""/>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="25" dependencies=""/>
    <Output valueReference="26" dependencies=""/>
    <Output valueReference="27" dependencies=""/>
    <Output valueReference="28" dependencies=""/>
    <InitialUnknown valueReference="0"/>
    <InitialUnknown valueReference="1"/>
    <InitialUnknown valueReference="2"/>
    <InitialUnknown valueReference="3"/>
    <InitialUnknown valueReference="4"/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="6"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="990"/>
    <InitialUnknown valueReference="991"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="24"/>
    <InitialUnknown valueReference="25"/>
    <InitialUnknown valueReference="26"/>
    <InitialUnknown valueReference="27"/>
    <InitialUnknown valueReference="28"/>
  </ModelStructure>
</fmiModelDescription>
