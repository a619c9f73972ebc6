<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table in fmu/src/vars/ by `cargo xtask fmu`. Do not edit. -->
<fmiModelDescription fmiVersion="3.0" modelName="DualAxisINS" instantiationToken="{7eeff4eb-b47f-b1d1-5805-d7689a626a32}" description="Dual-axis rotational INS simulator (Zheng et al. 2015): turntable, IMU errors, damped strapdown, TPR resets" generationTool="drins-fmu 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="DualAxisINS" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="true" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="deg">
      <BaseUnit rad="1" factor="1.7453292519943295e-2"/>
      <DisplayUnit name="rad" factor="1.7453292519943295e-2"/>
    </Unit>
    <Unit name="arcmin">
      <BaseUnit rad="1" factor="2.908882086657216e-4"/>
      <DisplayUnit name="deg" factor="1.6666666666666666e-2"/>
      <DisplayUnit name="arcsec" factor="60"/>
    </Unit>
    <Unit name="arcsec">
      <BaseUnit rad="1" factor="4.84813681109536e-6"/>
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
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="ug" factor="101971.62129779284"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="h" factor="2.777777777777778e-4"/>
    </Unit>
    <Unit name="h">
      <BaseUnit s="1" factor="3600"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="deg/s">
      <BaseUnit s="-1" rad="1" factor="1.7453292519943295e-2"/>
    </Unit>
    <Unit name="deg/s2">
      <BaseUnit s="-2" rad="1" factor="1.7453292519943295e-2"/>
    </Unit>
    <Unit name="deg/h">
      <BaseUnit s="-1" rad="1" factor="4.84813681109536e-6"/>
    </Unit>
    <Unit name="deg/h0.5">
    </Unit>
    <Unit name="deg/h/g">
      <BaseUnit m="-1" s="1" rad="1" factor="4.94372370900905e-7"/>
    </Unit>
    <Unit name="ug">
      <BaseUnit m="1" s="-2" factor="9.806649999999999e-6"/>
    </Unit>
    <Unit name="ug/Hz0.5">
    </Unit>
    <Unit name="ppm">
      <BaseUnit factor="0.000001"/>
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
    <Clock name="fix.clock" valueReference="16" description="Position fix clock (FMI 3.0 Event Mode): activating it takes fix.latitude/fix.longitude at this communication point, as a rising edge of fix.valid does" causality="input" variability="discrete" intervalVariability="triggered"/>
    <Float64 name="truth.latitude" valueReference="0" description="True geodetic latitude" causality="input" variability="continuous" intermediateUpdate="true" unit="deg" min="-89.5" max="89.5" start="30.3947"/>
    <Float64 name="truth.longitude" valueReference="1" description="True longitude" causality="input" variability="continuous" intermediateUpdate="true" unit="deg" min="-3600" max="3600" start="114.3494"/>
    <Float64 name="truth.height" valueReference="2" description="True height above the WGS-84 ellipsoid" causality="input" variability="continuous" intermediateUpdate="true" unit="m" min="-100000" max="100000" start="25"/>
    <Float64 name="truth.v_east" valueReference="3" description="True ground velocity, east" causality="input" variability="continuous" intermediateUpdate="true" unit="m/s" start="0"/>
    <Float64 name="truth.v_north" valueReference="4" description="True ground velocity, north" causality="input" variability="continuous" intermediateUpdate="true" unit="m/s" start="0"/>
    <Float64 name="truth.v_up" valueReference="5" description="True ground velocity, up" causality="input" variability="continuous" intermediateUpdate="true" unit="m/s" start="0"/>
    <Float64 name="truth.roll" valueReference="6" description="True roll (right side down positive)" causality="input" variability="continuous" intermediateUpdate="true" unit="deg" min="-180" max="180" start="0"/>
    <Float64 name="truth.pitch" valueReference="7" description="True pitch (nose up positive)" causality="input" variability="continuous" intermediateUpdate="true" unit="deg" min="-89" max="89" start="0"/>
    <Float64 name="truth.heading" valueReference="8" description="True heading, clockwise from north; may be unwrapped (taken modulo 360)" causality="input" variability="continuous" intermediateUpdate="true" unit="deg" min="-3600000" max="3600000" start="0"/>
    <Float64 name="local.x" valueReference="20" description="Local position x from origin.* (local_ned: north; local_enu: east)" causality="input" variability="continuous" intermediateUpdate="true" unit="m" min="-1000000" max="1000000" start="0"/>
    <Float64 name="local.y" valueReference="21" description="Local position y (local_ned: east; local_enu: north)" causality="input" variability="continuous" intermediateUpdate="true" unit="m" min="-1000000" max="1000000" start="0"/>
    <Float64 name="local.z" valueReference="22" description="Local position z (local_ned: down; local_enu: up); 0 = the height of origin.height" causality="input" variability="continuous" intermediateUpdate="true" unit="m" min="-100000" max="100000" start="0"/>
    <Float64 name="local.roll" valueReference="23" description="Roll, Z-Y-X Euler (local_ned: FRD body; local_enu: FLU body), right side down positive" causality="input" variability="continuous" intermediateUpdate="true" unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    <Float64 name="local.pitch" valueReference="24" description="Pitch, Z-Y-X Euler (local_ned, FRD: nose up positive; local_enu, FLU: nose down positive)" causality="input" variability="continuous" intermediateUpdate="true" unit="rad" min="-1.5533430342749532e0" max="1.5533430342749532" start="0"/>
    <Float64 name="local.yaw" valueReference="25" description="Yaw (local_ned: clockwise from north; local_enu: counter-clockwise from east); may be unwrapped" causality="input" variability="continuous" intermediateUpdate="true" unit="rad" min="-6.2831853071795864e4" max="62831.853071795864" start="0"/>
    <Float64 name="local.vx" valueReference="26" description="Velocity along local x (ignored when truth.derive_velocity)" causality="input" variability="continuous" intermediateUpdate="true" unit="m/s" start="0"/>
    <Float64 name="local.vy" valueReference="27" description="Velocity along local y (ignored when truth.derive_velocity)" causality="input" variability="continuous" intermediateUpdate="true" unit="m/s" start="0"/>
    <Float64 name="local.vz" valueReference="28" description="Velocity along local z (ignored when truth.derive_velocity)" causality="input" variability="continuous" intermediateUpdate="true" unit="m/s" start="0"/>
    <Float64 name="fix.latitude" valueReference="10" description="External position fix, latitude (taken on the rising edge of fix.valid)" causality="input" variability="discrete" clocks="16" unit="deg" min="-89.5" max="89.5" start="0"/>
    <Float64 name="fix.longitude" valueReference="11" description="External position fix, longitude" causality="input" variability="discrete" clocks="16" unit="deg" start="0"/>
    <Boolean name="fix.valid" valueReference="12" description="The fix is applied at the communication point where this turns true" causality="input" variability="discrete" start="false"/>
    <Float64 name="ref.v_east" valueReference="13" description="External damping reference velocity, east (used while ref.valid)" causality="input" variability="discrete" unit="m/s" start="0"/>
    <Float64 name="ref.v_north" valueReference="14" description="External damping reference velocity, north (used while ref.valid)" causality="input" variability="discrete" unit="m/s" start="0"/>
    <Boolean name="ref.valid" valueReference="15" description="true: damp against ref.v_*; false: internal reference (truth + log error)" causality="input" variability="discrete" start="false"/>
    <Int32 name="truth.frame" valueReference="150" description="Frame of the truth inputs [truth] frame: geodetic = 0, local_ned = 1, local_enu = 2" causality="parameter" variability="fixed" initial="exact" min="0" max="2" start="0"/>
    <Float64 name="origin.latitude" valueReference="151" description="Geodetic latitude of the origin of the local frame (local_ned, local_enu) [truth] origin_latitude_deg" causality="parameter" variability="fixed" initial="exact" unit="deg" min="-89.5" max="89.5" start="0"/>
    <Float64 name="origin.longitude" valueReference="152" description="Longitude of the origin of the local frame [truth] origin_longitude_deg" causality="parameter" variability="fixed" initial="exact" unit="deg" min="-180" max="180" start="0"/>
    <Float64 name="origin.height" valueReference="153" description="Height of the origin above the WGS-84 ellipsoid (local z = 0 there) [truth] origin_height_m" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100000" max="100000" start="0"/>
    <Boolean name="truth.derive_velocity" valueReference="154" description="true: the truth velocity is derived from the position inputs and the attitude rates from the attitude inputs (velocity inputs ignored) [truth] derive_velocity" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="gyro.bias_sigma" valueReference="100" description="Gyro constant bias, 1 sigma per axis (drawn per run) [sim] gyro.bias_sigma_deg_per_h" causality="parameter" variability="fixed" initial="exact" unit="deg/h" min="0" start="0.005"/>
    <Float64 name="gyro.arw" valueReference="101" description="Gyro angle random walk [sim] gyro.arw_deg_per_sqrt_h" causality="parameter" variability="fixed" initial="exact" unit="deg/h0.5" min="0" start="0.0007"/>
    <Float64 name="gyro.scale_factor_sigma" valueReference="102" description="Gyro scale factor error, 1 sigma [sim] gyro.scale_factor_sigma_ppm" causality="parameter" variability="fixed" initial="exact" unit="ppm" min="0" start="30"/>
    <Float64 name="gyro.misalignment_sigma" valueReference="103" description="Gyro misalignment, 1 sigma of each angle of eq (6) [sim] gyro.misalignment_sigma_arcsec" causality="parameter" variability="fixed" initial="exact" unit="arcsec" min="0" start="20"/>
    <Float64 name="gyro.g_sensitivity_sigma" valueReference="104" description="Gyro g-dependent bias, 1 sigma of each entry [sim] gyro.g_sensitivity_sigma_deg_per_h_per_g" causality="parameter" variability="fixed" initial="exact" unit="deg/h/g" min="0" start="0.0001"/>
    <Float64 name="gyro.bias_x" valueReference="105" description="Fixed gyro bias added on top of the draw, sensor x [sim] gyro.bias_deg_per_h[0]" causality="parameter" variability="fixed" initial="exact" unit="deg/h" start="0"/>
    <Float64 name="gyro.bias_y" valueReference="106" description="Fixed gyro bias added on top of the draw, sensor y [sim] gyro.bias_deg_per_h[1]" causality="parameter" variability="fixed" initial="exact" unit="deg/h" start="0"/>
    <Float64 name="gyro.bias_z" valueReference="107" description="Fixed gyro bias added on top of the draw, sensor z [sim] gyro.bias_deg_per_h[2]" causality="parameter" variability="fixed" initial="exact" unit="deg/h" start="0"/>
    <Float64 name="gyro.gm_sigma" valueReference="108" description="Gyro Gauss-Markov bias instability, 1 sigma (0 = off) [sim] gyro.gm_sigma_deg_per_h" causality="parameter" variability="fixed" initial="exact" unit="deg/h" min="0" start="0"/>
    <Float64 name="gyro.gm_tau" valueReference="109" description="Gyro Gauss-Markov correlation time [sim] gyro.gm_tau_s" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.001" start="3600"/>
    <Float64 name="accel.bias_sigma" valueReference="110" description="Accelerometer constant bias, 1 sigma per axis (drawn per run) [sim] accel.bias_sigma_ug" causality="parameter" variability="fixed" initial="exact" unit="ug" min="0" start="100"/>
    <Float64 name="accel.vrw" valueReference="111" description="Accelerometer velocity random walk [sim] accel.vrw_ug_per_sqrt_hz" causality="parameter" variability="fixed" initial="exact" unit="ug/Hz0.5" min="0" start="50"/>
    <Float64 name="accel.scale_factor_sigma" valueReference="112" description="Accelerometer scale factor error, 1 sigma [sim] accel.scale_factor_sigma_ppm" causality="parameter" variability="fixed" initial="exact" unit="ppm" min="0" start="30"/>
    <Float64 name="accel.misalignment_sigma" valueReference="113" description="Accelerometer misalignment, 1 sigma of each angle of eq (7) [sim] accel.misalignment_sigma_arcsec" causality="parameter" variability="fixed" initial="exact" unit="arcsec" min="0" start="20"/>
    <Float64 name="accel.bias_x" valueReference="114" description="Fixed accelerometer bias added on top of the draw, sensor x [sim] accel.bias_ug[0]" causality="parameter" variability="fixed" initial="exact" unit="ug" start="0"/>
    <Float64 name="accel.bias_y" valueReference="115" description="Fixed accelerometer bias added on top of the draw, sensor y [sim] accel.bias_ug[1]" causality="parameter" variability="fixed" initial="exact" unit="ug" start="0"/>
    <Float64 name="accel.bias_z" valueReference="116" description="Fixed accelerometer bias added on top of the draw, sensor z [sim] accel.bias_ug[2]" causality="parameter" variability="fixed" initial="exact" unit="ug" start="0"/>
    <Float64 name="accel.gm_sigma" valueReference="117" description="Accelerometer Gauss-Markov bias instability, 1 sigma (0 = off) [sim] accel.gm_sigma_ug" causality="parameter" variability="fixed" initial="exact" unit="ug" min="0" start="0"/>
    <Float64 name="accel.gm_tau" valueReference="118" description="Accelerometer Gauss-Markov correlation time [sim] accel.gm_tau_s" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.001" start="3600"/>
    <Float64 name="gyro.scale_factor_x" valueReference="160" description="Fixed gyro scale factor residual added on top of the draw, sensor x (diagonal of S_g) [sim] gyro.scale_factor_ppm[0]" causality="parameter" variability="fixed" initial="exact" unit="ppm" min="-100000" max="100000" start="0"/>
    <Float64 name="gyro.scale_factor_y" valueReference="161" description="Fixed gyro scale factor residual added on top of the draw, sensor y (diagonal of S_g) [sim] gyro.scale_factor_ppm[1]" causality="parameter" variability="fixed" initial="exact" unit="ppm" min="-100000" max="100000" start="0"/>
    <Float64 name="gyro.scale_factor_z" valueReference="162" description="Fixed gyro scale factor residual added on top of the draw, sensor z (diagonal of S_g) [sim] gyro.scale_factor_ppm[2]" causality="parameter" variability="fixed" initial="exact" unit="ppm" min="-100000" max="100000" start="0"/>
    <Float64 name="gyro.misalignment_yz" valueReference="163" description="Fixed gyro misalignment beta_yz of eq (6), added on top of the draw [sim] gyro.misalignment_arcsec.yz" causality="parameter" variability="fixed" initial="exact" unit="arcsec" min="-20000" max="20000" start="0"/>
    <Float64 name="gyro.misalignment_zy" valueReference="164" description="Fixed gyro misalignment beta_zy of eq (6), added on top of the draw [sim] gyro.misalignment_arcsec.zy" causality="parameter" variability="fixed" initial="exact" unit="arcsec" min="-20000" max="20000" start="0"/>
    <Float64 name="gyro.misalignment_zx" valueReference="165" description="Fixed gyro misalignment beta_zx of eq (6), added on top of the draw [sim] gyro.misalignment_arcsec.zx" causality="parameter" variability="fixed" initial="exact" unit="arcsec" min="-20000" max="20000" start="0"/>
    <Float64 name="gyro.g_sensitivity_xx" valueReference="166" description="Fixed g-dependent gyro bias K_g, gyro x per g of specific force along x, added on top of the draw [sim] gyro.g_sensitivity_deg_per_h_per_g[0][0]" causality="parameter" variability="fixed" initial="exact" unit="deg/h/g" min="-1000" max="1000" start="0"/>
    <Float64 name="gyro.g_sensitivity_xy" valueReference="167" description="Fixed g-dependent gyro bias K_g, gyro x per g of specific force along y, added on top of the draw [sim] gyro.g_sensitivity_deg_per_h_per_g[0][1]" causality="parameter" variability="fixed" initial="exact" unit="deg/h/g" min="-1000" max="1000" start="0"/>
    <Float64 name="gyro.g_sensitivity_xz" valueReference="168" description="Fixed g-dependent gyro bias K_g, gyro x per g of specific force along z, added on top of the draw [sim] gyro.g_sensitivity_deg_per_h_per_g[0][2]" causality="parameter" variability="fixed" initial="exact" unit="deg/h/g" min="-1000" max="1000" start="0"/>
    <Float64 name="gyro.g_sensitivity_yx" valueReference="169" description="Fixed g-dependent gyro bias K_g, gyro y per g of specific force along x, added on top of the draw [sim] gyro.g_sensitivity_deg_per_h_per_g[1][0]" causality="parameter" variability="fixed" initial="exact" unit="deg/h/g" min="-1000" max="1000" start="0"/>
    <Float64 name="gyro.g_sensitivity_yy" valueReference="170" description="Fixed g-dependent gyro bias K_g, gyro y per g of specific force along y, added on top of the draw [sim] gyro.g_sensitivity_deg_per_h_per_g[1][1]" causality="parameter" variability="fixed" initial="exact" unit="deg/h/g" min="-1000" max="1000" start="0"/>
    <Float64 name="gyro.g_sensitivity_yz" valueReference="171" description="Fixed g-dependent gyro bias K_g, gyro y per g of specific force along z, added on top of the draw [sim] gyro.g_sensitivity_deg_per_h_per_g[1][2]" causality="parameter" variability="fixed" initial="exact" unit="deg/h/g" min="-1000" max="1000" start="0"/>
    <Float64 name="gyro.g_sensitivity_zx" valueReference="172" description="Fixed g-dependent gyro bias K_g, gyro z per g of specific force along x, added on top of the draw [sim] gyro.g_sensitivity_deg_per_h_per_g[2][0]" causality="parameter" variability="fixed" initial="exact" unit="deg/h/g" min="-1000" max="1000" start="0"/>
    <Float64 name="gyro.g_sensitivity_zy" valueReference="173" description="Fixed g-dependent gyro bias K_g, gyro z per g of specific force along y, added on top of the draw [sim] gyro.g_sensitivity_deg_per_h_per_g[2][1]" causality="parameter" variability="fixed" initial="exact" unit="deg/h/g" min="-1000" max="1000" start="0"/>
    <Float64 name="gyro.g_sensitivity_zz" valueReference="174" description="Fixed g-dependent gyro bias K_g, gyro z per g of specific force along z, added on top of the draw [sim] gyro.g_sensitivity_deg_per_h_per_g[2][2]" causality="parameter" variability="fixed" initial="exact" unit="deg/h/g" min="-1000" max="1000" start="0"/>
    <Float64 name="accel.scale_factor_x" valueReference="175" description="Fixed accelerometer scale factor residual added on top of the draw, sensor x (diagonal of S_a) [sim] accel.scale_factor_ppm[0]" causality="parameter" variability="fixed" initial="exact" unit="ppm" min="-100000" max="100000" start="0"/>
    <Float64 name="accel.scale_factor_y" valueReference="176" description="Fixed accelerometer scale factor residual added on top of the draw, sensor y (diagonal of S_a) [sim] accel.scale_factor_ppm[1]" causality="parameter" variability="fixed" initial="exact" unit="ppm" min="-100000" max="100000" start="0"/>
    <Float64 name="accel.scale_factor_z" valueReference="177" description="Fixed accelerometer scale factor residual added on top of the draw, sensor z (diagonal of S_a) [sim] accel.scale_factor_ppm[2]" causality="parameter" variability="fixed" initial="exact" unit="ppm" min="-100000" max="100000" start="0"/>
    <Float64 name="accel.misalignment_xz" valueReference="178" description="Fixed accelerometer misalignment eta_xz of eq (7), added on top of the draw [sim] accel.misalignment_arcsec.xz" causality="parameter" variability="fixed" initial="exact" unit="arcsec" min="-20000" max="20000" start="0"/>
    <Float64 name="accel.misalignment_xy" valueReference="179" description="Fixed accelerometer misalignment eta_xy of eq (7), added on top of the draw [sim] accel.misalignment_arcsec.xy" causality="parameter" variability="fixed" initial="exact" unit="arcsec" min="-20000" max="20000" start="0"/>
    <Float64 name="accel.misalignment_yz" valueReference="180" description="Fixed accelerometer misalignment eta_yz of eq (7), added on top of the draw [sim] accel.misalignment_arcsec.yz" causality="parameter" variability="fixed" initial="exact" unit="arcsec" min="-20000" max="20000" start="0"/>
    <Float64 name="accel.misalignment_yx" valueReference="181" description="Fixed accelerometer misalignment eta_yx of eq (7), added on top of the draw [sim] accel.misalignment_arcsec.yx" causality="parameter" variability="fixed" initial="exact" unit="arcsec" min="-20000" max="20000" start="0"/>
    <Float64 name="accel.misalignment_zy" valueReference="182" description="Fixed accelerometer misalignment eta_zy of eq (7), added on top of the draw [sim] accel.misalignment_arcsec.zy" causality="parameter" variability="fixed" initial="exact" unit="arcsec" min="-20000" max="20000" start="0"/>
    <Float64 name="accel.misalignment_zx" valueReference="183" description="Fixed accelerometer misalignment eta_zx of eq (7), added on top of the draw [sim] accel.misalignment_arcsec.zx" causality="parameter" variability="fixed" initial="exact" unit="arcsec" min="-20000" max="20000" start="0"/>
    <Float64 name="imu.rate" valueReference="119" description="IMU output rate [sim] imu_rate_hz" causality="parameter" variability="fixed" initial="exact" unit="Hz" min="1" max="100000" start="200"/>
    <Int32 name="turntable.scheme" valueReference="120" description="Rotation scheme [sim] turntable.scheme: none = 0, single_axis_4 = 1, dual_axis_16 = 2" causality="parameter" variability="fixed" initial="exact" min="0" max="2" start="2"/>
    <Float64 name="turntable.rate" valueReference="121" description="Gimbal rotation rate [sim] turntable.rate_deg_per_s" causality="parameter" variability="fixed" initial="exact" unit="deg/s" min="0.001" start="10"/>
    <Float64 name="turntable.accel" valueReference="122" description="Gimbal rotation acceleration [sim] turntable.accel_deg_per_s2" causality="parameter" variability="fixed" initial="exact" unit="deg/s2" min="0.001" start="10"/>
    <Float64 name="turntable.dwell" valueReference="123" description="Dwell after each rotation [sim] turntable.dwell_s" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" start="180"/>
    <Float64 name="turntable.encoder_noise" valueReference="124" description="Encoder angle noise, 1 sigma [sim] turntable.encoder_noise_arcsec" causality="parameter" variability="fixed" initial="exact" unit="arcsec" min="0" start="18"/>
    <Float64 name="align.error_east" valueReference="125" description="Initial attitude error phi_E [sim] align.error_east_arcmin" causality="parameter" variability="fixed" initial="exact" unit="arcmin" start="0"/>
    <Float64 name="align.error_north" valueReference="126" description="Initial attitude error phi_N [sim] align.error_north_arcmin" causality="parameter" variability="fixed" initial="exact" unit="arcmin" start="0"/>
    <Float64 name="align.error_up" valueReference="127" description="Initial attitude error phi_U [sim] align.error_up_arcmin" causality="parameter" variability="fixed" initial="exact" unit="arcmin" start="0"/>
    <Boolean name="damping.enabled" valueReference="128" description="Horizontal velocity damping on/off [sim] damping.enabled" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="damping.ratio" valueReference="129" description="Damping ratio zeta [sim] damping.ratio" causality="parameter" variability="fixed" initial="exact" min="0" max="5" start="0.707"/>
    <Float64 name="damping.log_scale_factor" valueReference="130" description="Scale factor error of the internal velocity reference (log) [sim] damping.log.scale_factor_ppm" causality="parameter" variability="fixed" initial="exact" unit="ppm" start="0"/>
    <Float64 name="damping.log_bias_east" valueReference="131" description="Bias of the internal velocity reference, east [sim] damping.log.bias_east_mps" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="0"/>
    <Float64 name="damping.log_bias_north" valueReference="132" description="Bias of the internal velocity reference, north [sim] damping.log.bias_north_mps" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="0"/>
    <Float64 name="damping.log_noise" valueReference="133" description="White noise of the internal velocity reference, 1 sigma per tick [sim] damping.log.noise_mps" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="0" start="0"/>
    <Float64 name="damping.height_noise" valueReference="134" description="Height reference noise, 1 sigma per tick [sim] damping.height_noise_m" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="0"/>
    <Float64 name="damping.vertical_time_constant" valueReference="135" description="Time constant of the vertical-channel loop [sim] damping.vertical_time_constant_s" causality="parameter" variability="fixed" initial="exact" unit="s" min="10" start="100"/>
    <Int32 name="damping.vertical_mode" valueReference="198" description="Vertical channel [sim] damping.vertical_mode: loop = 0, hold = 1, free = 2" causality="parameter" variability="fixed" initial="exact" min="0" max="2" start="0"/>
    <Int32 name="reset.method" valueReference="136" description="Position reset method [sim] reset.method: none = 0, conventional = 1, tpr = 2, tpr_lag = 3, tpr_ls = 4, kalman = 5" causality="parameter" variability="fixed" initial="exact" min="0" max="5" start="0"/>
    <Float64 name="reset.t1" valueReference="137" description="First scheduled fix (0 = none) [sim] reset.fix_times_h[0]" causality="parameter" variability="fixed" initial="exact" unit="h" min="0" start="0"/>
    <Float64 name="reset.t2" valueReference="138" description="Second scheduled fix (0 = none) [sim] reset.fix_times_h[1]" causality="parameter" variability="fixed" initial="exact" unit="h" min="0" start="0"/>
    <Float64 name="reset.t3" valueReference="184" description="Scheduled fix 3 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[2]" causality="parameter" variability="fixed" initial="exact" unit="h" min="0" start="0"/>
    <Float64 name="reset.t4" valueReference="185" description="Scheduled fix 4 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[3]" causality="parameter" variability="fixed" initial="exact" unit="h" min="0" start="0"/>
    <Float64 name="reset.t5" valueReference="186" description="Scheduled fix 5 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[4]" causality="parameter" variability="fixed" initial="exact" unit="h" min="0" start="0"/>
    <Float64 name="reset.t6" valueReference="187" description="Scheduled fix 6 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[5]" causality="parameter" variability="fixed" initial="exact" unit="h" min="0" start="0"/>
    <Float64 name="reset.t7" valueReference="188" description="Scheduled fix 7 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[6]" causality="parameter" variability="fixed" initial="exact" unit="h" min="0" start="0"/>
    <Float64 name="reset.t8" valueReference="189" description="Scheduled fix 8 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[7]" causality="parameter" variability="fixed" initial="exact" unit="h" min="0" start="0"/>
    <Float64 name="reset.t9" valueReference="190" description="Scheduled fix 9 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[8]" causality="parameter" variability="fixed" initial="exact" unit="h" min="0" start="0"/>
    <Float64 name="reset.t10" valueReference="191" description="Scheduled fix 10 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[9]" causality="parameter" variability="fixed" initial="exact" unit="h" min="0" start="0"/>
    <Float64 name="reset.t11" valueReference="192" description="Scheduled fix 11 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[10]" causality="parameter" variability="fixed" initial="exact" unit="h" min="0" start="0"/>
    <Float64 name="reset.t12" valueReference="193" description="Scheduled fix 12 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[11]" causality="parameter" variability="fixed" initial="exact" unit="h" min="0" start="0"/>
    <Float64 name="reset.t13" valueReference="194" description="Scheduled fix 13 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[12]" causality="parameter" variability="fixed" initial="exact" unit="h" min="0" start="0"/>
    <Float64 name="reset.t14" valueReference="195" description="Scheduled fix 14 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[13]" causality="parameter" variability="fixed" initial="exact" unit="h" min="0" start="0"/>
    <Float64 name="reset.t15" valueReference="196" description="Scheduled fix 15 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[14]" causality="parameter" variability="fixed" initial="exact" unit="h" min="0" start="0"/>
    <Float64 name="reset.t16" valueReference="197" description="Scheduled fix 16 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[15]" causality="parameter" variability="fixed" initial="exact" unit="h" min="0" start="0"/>
    <Float64 name="fix.noise" valueReference="139" description="Horizontal noise of the scheduled fixes, 1 sigma per axis [sim] reset.fix_noise_m" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="0"/>
    <Int32 name="seed" valueReference="140" description="Seed of every random stream [sim] seed" causality="parameter" variability="fixed" initial="exact" min="0" start="1"/>
    <Float64 name="metrics.t2" valueReference="147" description="Second fix time t2 of the metrics.* outputs (0 = the second scheduled fix reset.t*; set it for external fixes)" causality="parameter" variability="fixed" initial="exact" unit="h" min="0" start="0"/>
    <Float64 name="metrics.window" valueReference="148" description="Window W after t2 of metrics.max_radial_window (the paper's 51 h)" causality="parameter" variability="fixed" initial="exact" unit="h" min="0" start="51"/>
    <Float64 name="plausibility.speed_warn" valueReference="141" description="Ground speed of the truth inputs above which fmi2Warning is returned (once per episode) [sim] plausibility.speed_warn_mps" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="0.001" start="100"/>
    <Float64 name="plausibility.speed_max" valueReference="142" description="Ground speed of the truth inputs above which fmi2DoStep fails [sim] plausibility.speed_max_mps" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="0.001" start="400"/>
    <Float64 name="plausibility.accel_warn" valueReference="143" description="Acceleration implied by the velocity inputs over a step, warning bound [sim] plausibility.accel_warn_mps2" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="0.001" start="20"/>
    <Float64 name="plausibility.accel_max" valueReference="144" description="Acceleration implied by the velocity inputs over a step, error bound [sim] plausibility.accel_max_mps2" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="0.001" start="100"/>
    <Float64 name="plausibility.jump_warn" valueReference="145" description="Distance of the truth inputs from the internal truth, warning bound [sim] plausibility.jump_warn_m" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" start="100"/>
    <Float64 name="plausibility.jump_max" valueReference="146" description="Distance of the truth inputs from the internal truth, error bound (inputs not connected at initialization?) [sim] plausibility.jump_max_m" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" start="10000"/>
    <Float64 name="ins.latitude" valueReference="200" description="INS latitude" causality="output" variability="continuous" initial="calculated" unit="deg"/>
    <Float64 name="ins.longitude" valueReference="201" description="INS longitude in [-180, 180)" causality="output" variability="continuous" initial="calculated" unit="deg"/>
    <Float64 name="ins.height" valueReference="202" description="INS height" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ins.v_east" valueReference="203" description="INS velocity, east" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ins.v_north" valueReference="204" description="INS velocity, north" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ins.v_up" valueReference="205" description="INS velocity, up" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ins.roll" valueReference="206" description="INS vehicle roll" causality="output" variability="continuous" initial="calculated" unit="deg"/>
    <Float64 name="ins.pitch" valueReference="207" description="INS vehicle pitch" causality="output" variability="continuous" initial="calculated" unit="deg"/>
    <Float64 name="ins.heading" valueReference="208" description="INS vehicle heading in [0, 360)" causality="output" variability="continuous" initial="calculated" unit="deg"/>
    <Float64 name="error.north" valueReference="210" description="Position error north (INS - truth)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="error.east" valueReference="211" description="Position error east (INS - truth)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="error.up" valueReference="233" description="Height error (INS - truth)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="error.radial" valueReference="212" description="Horizontal radial position error" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="error.delta_latitude" valueReference="234" description="Latitude error delta-L (INS - truth)" causality="output" variability="continuous" initial="calculated" unit="arcmin"/>
    <Float64 name="error.delta_longitude" valueReference="235" description="Longitude error delta-lambda (INS - truth)" causality="output" variability="continuous" initial="calculated" unit="arcmin"/>
    <Float64 name="error.phi_east" valueReference="213" description="Attitude error phi_E" causality="output" variability="continuous" initial="calculated" unit="arcmin"/>
    <Float64 name="error.phi_north" valueReference="214" description="Attitude error phi_N" causality="output" variability="continuous" initial="calculated" unit="arcmin"/>
    <Float64 name="error.phi_up" valueReference="215" description="Attitude error phi_U (&gt; 0: INS heading too large)" causality="output" variability="continuous" initial="calculated" unit="arcmin"/>
    <Float64 name="error.psi_east" valueReference="236" description="Psi-angle error psi_E = phi_E - delta-theta_E (eq 8)" causality="output" variability="continuous" initial="calculated" unit="arcmin"/>
    <Float64 name="error.psi_north" valueReference="237" description="Psi-angle error psi_N = phi_N - delta-theta_N (eq 8)" causality="output" variability="continuous" initial="calculated" unit="arcmin"/>
    <Float64 name="error.psi_up" valueReference="216" description="Psi-angle error psi_U = phi_U - delta-theta_U" causality="output" variability="continuous" initial="calculated" unit="arcmin"/>
    <Float64 name="error.roll" valueReference="238" description="Vehicle roll error, INS - truth (wrapped to [-180, 180) deg)" causality="output" variability="continuous" initial="calculated" unit="arcmin"/>
    <Float64 name="error.pitch" valueReference="239" description="Vehicle pitch error, INS - truth" causality="output" variability="continuous" initial="calculated" unit="arcmin"/>
    <Float64 name="error.heading" valueReference="217" description="Vehicle heading error, INS - truth" causality="output" variability="continuous" initial="calculated" unit="arcmin"/>
    <Float64 name="error.v_east" valueReference="218" description="Velocity error east (INS - truth)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="error.v_north" valueReference="219" description="Velocity error north (INS - truth)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="error.v_up" valueReference="240" description="Velocity error up (INS - truth)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="turntable.inner" valueReference="220" description="Inner (azimuth) gimbal angle, encoder reading" causality="output" variability="continuous" initial="calculated" unit="deg"/>
    <Float64 name="turntable.outer" valueReference="221" description="Outer (roll) gimbal angle, encoder reading" causality="output" variability="continuous" initial="calculated" unit="deg"/>
    <Int32 name="turntable.position" valueReference="222" description="Index of the current scheme position" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="tpr.azimuth_estimate" valueReference="223" description="TPR azimuth error estimate of the last reset pair (0 before the first)" causality="output" variability="continuous" initial="calculated" unit="arcmin"/>
    <Int32 name="reset.count" valueReference="224" description="Number of position resets applied" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="reset.last_time" valueReference="225" description="Time of the last reset (-1 before the first)" causality="output" variability="continuous" initial="calculated" unit="s"/>
    <Float64 name="truth.tracking_error" valueReference="226" description="Distance of the internal truth from the truth inputs at the start of the last step" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="imu.gyro_x" valueReference="227" description="Mean measured angular rate over the last step, sensor x" causality="output" variability="continuous" initial="calculated" unit="deg/h"/>
    <Float64 name="imu.gyro_y" valueReference="228" description="Mean measured angular rate over the last step, sensor y" causality="output" variability="continuous" initial="calculated" unit="deg/h"/>
    <Float64 name="imu.gyro_z" valueReference="229" description="Mean measured angular rate over the last step, sensor z" causality="output" variability="continuous" initial="calculated" unit="deg/h"/>
    <Float64 name="imu.accel_x" valueReference="230" description="Mean measured specific force over the last step, sensor x" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="imu.accel_y" valueReference="231" description="Mean measured specific force over the last step, sensor y" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="imu.accel_z" valueReference="232" description="Mean measured specific force over the last step, sensor z" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="nav.x" valueReference="250" description="INS position in the local frame of truth.frame: local_ned north; local_enu and geodetic east (from origin.*; geodetic: from the start point)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="nav.y" valueReference="251" description="INS position in the local frame: local_ned east; local_enu and geodetic north" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="nav.z" valueReference="252" description="INS position in the local frame: local_ned down; local_enu and geodetic up" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="nav.roll" valueReference="253" description="INS roll in the local frame (Z-Y-X Euler angles of an FRD body in NED, of an FLU body in ENU)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="nav.pitch" valueReference="254" description="INS pitch in the local frame (NED: nose up positive; ENU, FLU body: nose down positive)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="nav.yaw" valueReference="255" description="INS yaw in the local frame in (-pi, pi] (NED: clockwise from north; ENU: counter-clockwise from east)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="nav.vx" valueReference="256" description="INS velocity along the local x axis" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="nav.vy" valueReference="257" description="INS velocity along the local y axis" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="nav.vz" valueReference="258" description="INS velocity along the local z axis" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="metrics.phi_up_before_t2" valueReference="300" description="phi_U at the last communication point before t2 (drins::metrics)" causality="output" variability="continuous" initial="calculated" unit="arcmin"/>
    <Float64 name="metrics.phi_up_after_t2" valueReference="301" description="phi_U at the first communication point at or after t2: the residual azimuth error (0 before)" causality="output" variability="continuous" initial="calculated" unit="arcmin"/>
    <Float64 name="metrics.max_radial_window" valueReference="302" description="Max radial error over t2 &lt;= t &lt;= t2 + metrics.window" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="metrics.max_radial_after_t2" valueReference="303" description="Max radial error over t &gt;= t2" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="metrics.rms_radial_after_t2" valueReference="304" description="RMS radial error over the communication points t &gt;= t2 (0 before)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Int32 name="status" valueReference="990" description="Health of the instance, readable in every state (Error included): 0 ok, 1 a call returned a warning since instantiation or reset (the last one in status.message), 2 a call failed and the instance is in Error (why in status.message)" causality="output" variability="discrete" initial="calculated" min="0" max="2"/>
    <String name="status.message" valueReference="991" description="The message of the call that put the instance in Error (status 2), else of the last warning (status 1), else empty" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="200" dependencies=""/>
    <Output valueReference="201" dependencies=""/>
    <Output valueReference="202" dependencies=""/>
    <Output valueReference="203" dependencies=""/>
    <Output valueReference="204" dependencies=""/>
    <Output valueReference="205" dependencies=""/>
    <Output valueReference="206" dependencies=""/>
    <Output valueReference="207" dependencies=""/>
    <Output valueReference="208" dependencies=""/>
    <Output valueReference="210" dependencies=""/>
    <Output valueReference="211" dependencies=""/>
    <Output valueReference="233" dependencies=""/>
    <Output valueReference="212" dependencies=""/>
    <Output valueReference="234" dependencies=""/>
    <Output valueReference="235" dependencies=""/>
    <Output valueReference="213" dependencies=""/>
    <Output valueReference="214" dependencies=""/>
    <Output valueReference="215" dependencies=""/>
    <Output valueReference="236" dependencies=""/>
    <Output valueReference="237" dependencies=""/>
    <Output valueReference="216" dependencies=""/>
    <Output valueReference="238" dependencies=""/>
    <Output valueReference="239" dependencies=""/>
    <Output valueReference="217" dependencies=""/>
    <Output valueReference="218" dependencies=""/>
    <Output valueReference="219" dependencies=""/>
    <Output valueReference="240" dependencies=""/>
    <Output valueReference="220" dependencies=""/>
    <Output valueReference="221" dependencies=""/>
    <Output valueReference="222" dependencies=""/>
    <Output valueReference="223" dependencies=""/>
    <Output valueReference="224" dependencies=""/>
    <Output valueReference="225" dependencies=""/>
    <Output valueReference="226" dependencies=""/>
    <Output valueReference="227" dependencies=""/>
    <Output valueReference="228" dependencies=""/>
    <Output valueReference="229" dependencies=""/>
    <Output valueReference="230" dependencies=""/>
    <Output valueReference="231" dependencies=""/>
    <Output valueReference="232" dependencies=""/>
    <Output valueReference="250" dependencies=""/>
    <Output valueReference="251" dependencies=""/>
    <Output valueReference="252" dependencies=""/>
    <Output valueReference="253" dependencies=""/>
    <Output valueReference="254" dependencies=""/>
    <Output valueReference="255" dependencies=""/>
    <Output valueReference="256" dependencies=""/>
    <Output valueReference="257" dependencies=""/>
    <Output valueReference="258" dependencies=""/>
    <Output valueReference="300" dependencies=""/>
    <Output valueReference="301" dependencies=""/>
    <Output valueReference="302" dependencies=""/>
    <Output valueReference="303" dependencies=""/>
    <Output valueReference="304" dependencies=""/>
    <Output valueReference="990" dependencies=""/>
    <Output valueReference="991" dependencies=""/>
    <InitialUnknown valueReference="200"/>
    <InitialUnknown valueReference="201"/>
    <InitialUnknown valueReference="202"/>
    <InitialUnknown valueReference="203"/>
    <InitialUnknown valueReference="204"/>
    <InitialUnknown valueReference="205"/>
    <InitialUnknown valueReference="206"/>
    <InitialUnknown valueReference="207"/>
    <InitialUnknown valueReference="208"/>
    <InitialUnknown valueReference="210"/>
    <InitialUnknown valueReference="211"/>
    <InitialUnknown valueReference="233"/>
    <InitialUnknown valueReference="212"/>
    <InitialUnknown valueReference="234"/>
    <InitialUnknown valueReference="235"/>
    <InitialUnknown valueReference="213"/>
    <InitialUnknown valueReference="214"/>
    <InitialUnknown valueReference="215"/>
    <InitialUnknown valueReference="236"/>
    <InitialUnknown valueReference="237"/>
    <InitialUnknown valueReference="216"/>
    <InitialUnknown valueReference="238"/>
    <InitialUnknown valueReference="239"/>
    <InitialUnknown valueReference="217"/>
    <InitialUnknown valueReference="218"/>
    <InitialUnknown valueReference="219"/>
    <InitialUnknown valueReference="240"/>
    <InitialUnknown valueReference="220"/>
    <InitialUnknown valueReference="221"/>
    <InitialUnknown valueReference="222"/>
    <InitialUnknown valueReference="223"/>
    <InitialUnknown valueReference="224"/>
    <InitialUnknown valueReference="225"/>
    <InitialUnknown valueReference="226"/>
    <InitialUnknown valueReference="227"/>
    <InitialUnknown valueReference="228"/>
    <InitialUnknown valueReference="229"/>
    <InitialUnknown valueReference="230"/>
    <InitialUnknown valueReference="231"/>
    <InitialUnknown valueReference="232"/>
    <InitialUnknown valueReference="250"/>
    <InitialUnknown valueReference="251"/>
    <InitialUnknown valueReference="252"/>
    <InitialUnknown valueReference="253"/>
    <InitialUnknown valueReference="254"/>
    <InitialUnknown valueReference="255"/>
    <InitialUnknown valueReference="256"/>
    <InitialUnknown valueReference="257"/>
    <InitialUnknown valueReference="258"/>
    <InitialUnknown valueReference="300"/>
    <InitialUnknown valueReference="301"/>
    <InitialUnknown valueReference="302"/>
    <InitialUnknown valueReference="303"/>
    <InitialUnknown valueReference="304"/>
    <InitialUnknown valueReference="990"/>
    <InitialUnknown valueReference="991"/>
  </ModelStructure>
</fmiModelDescription>
