<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table in fmu/src/vars/ by `cargo xtask fmu`. Do not edit. -->
<fmiModelDescription fmiVersion="2.0" modelName="DualAxisINS" guid="{b89903b5-8e1f-0e36-c5ee-b5873c92b949}" description="Dual-axis rotational INS simulator (Zheng et al. 2015): turntable, IMU errors, damped strapdown, TPR resets" generationTool="drins-fmu 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="DualAxisINS" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Category name="logStatusError" description="Calls that return fmi2Error (always logged)"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logEvents" description="Position fixes, resets, initialization"/>
    <Category name="logCalls" description="Every FMI call (verbose)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="3600" stepSize="1"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="truth.latitude" valueReference="0" description="True geodetic latitude" causality="input" variability="continuous">
      <Real unit="deg" min="-89.5" max="89.5" start="30.3947"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="truth.longitude" valueReference="1" description="True longitude" causality="input" variability="continuous">
      <Real unit="deg" min="-3600" max="3600" start="114.3494"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="truth.height" valueReference="2" description="True height above the WGS-84 ellipsoid" causality="input" variability="continuous">
      <Real unit="m" min="-100000" max="100000" start="25"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="truth.v_east" valueReference="3" description="True ground velocity, east" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="truth.v_north" valueReference="4" description="True ground velocity, north" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="truth.v_up" valueReference="5" description="True ground velocity, up" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="truth.roll" valueReference="6" description="True roll (right side down positive)" causality="input" variability="continuous">
      <Real unit="deg" min="-180" max="180" start="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="truth.pitch" valueReference="7" description="True pitch (nose up positive)" causality="input" variability="continuous">
      <Real unit="deg" min="-89" max="89" start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="truth.heading" valueReference="8" description="True heading, clockwise from north; may be unwrapped (taken modulo 360)" causality="input" variability="continuous">
      <Real unit="deg" min="-3600000" max="3600000" start="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="local.x" valueReference="20" description="Local position x from origin.* (local_ned: north; local_enu: east)" causality="input" variability="continuous">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="local.y" valueReference="21" description="Local position y (local_ned: east; local_enu: north)" causality="input" variability="continuous">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="local.z" valueReference="22" description="Local position z (local_ned: down; local_enu: up); 0 = the height of origin.height" causality="input" variability="continuous">
      <Real unit="m" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="local.roll" valueReference="23" description="Roll, Z-Y-X Euler (local_ned: FRD body; local_enu: FLU body), right side down positive" causality="input" variability="continuous">
      <Real unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="local.pitch" valueReference="24" description="Pitch, Z-Y-X Euler (local_ned, FRD: nose up positive; local_enu, FLU: nose down positive)" causality="input" variability="continuous">
      <Real unit="rad" min="-1.5533430342749532e0" max="1.5533430342749532" start="0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="local.yaw" valueReference="25" description="Yaw (local_ned: clockwise from north; local_enu: counter-clockwise from east); may be unwrapped" causality="input" variability="continuous">
      <Real unit="rad" min="-6.2831853071795864e4" max="62831.853071795864" start="0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="local.vx" valueReference="26" description="Velocity along local x (ignored when truth.derive_velocity)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="local.vy" valueReference="27" description="Velocity along local y (ignored when truth.derive_velocity)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="local.vz" valueReference="28" description="Velocity along local z (ignored when truth.derive_velocity)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="fix.latitude" valueReference="10" description="External position fix, latitude (taken on the rising edge of fix.valid)" causality="input" variability="discrete">
      <Real unit="deg" min="-89.5" max="89.5" start="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="fix.longitude" valueReference="11" description="External position fix, longitude" causality="input" variability="discrete">
      <Real unit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="fix.valid" valueReference="12" description="The fix is applied at the communication point where this turns true" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="ref.v_east" valueReference="13" description="External damping reference velocity, east (used while ref.valid)" causality="input" variability="discrete">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="ref.v_north" valueReference="14" description="External damping reference velocity, north (used while ref.valid)" causality="input" variability="discrete">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="ref.valid" valueReference="15" description="true: damp against ref.v_*; false: internal reference (truth + log error)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="truth.frame" valueReference="150" description="Frame of the truth inputs [truth] frame: geodetic = 0, local_ned = 1, local_enu = 2" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="origin.latitude" valueReference="151" description="Geodetic latitude of the origin of the local frame (local_ned, local_enu) [truth] origin_latitude_deg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg" min="-89.5" max="89.5" start="0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="origin.longitude" valueReference="152" description="Longitude of the origin of the local frame [truth] origin_longitude_deg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg" min="-180" max="180" start="0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="origin.height" valueReference="153" description="Height of the origin above the WGS-84 ellipsoid (local z = 0 there) [truth] origin_height_m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="truth.derive_velocity" valueReference="154" description="true: the truth velocity is derived from the position inputs and the attitude rates from the attitude inputs (velocity inputs ignored) [truth] derive_velocity" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="gyro.bias_sigma" valueReference="100" description="Gyro constant bias, 1 sigma per axis (drawn per run) [sim] gyro.bias_sigma_deg_per_h" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg/h" min="0" start="0.005"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="gyro.arw" valueReference="101" description="Gyro angle random walk [sim] gyro.arw_deg_per_sqrt_h" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg/h0.5" min="0" start="0.0007"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="gyro.scale_factor_sigma" valueReference="102" description="Gyro scale factor error, 1 sigma [sim] gyro.scale_factor_sigma_ppm" causality="parameter" variability="fixed" initial="exact">
      <Real unit="ppm" min="0" start="30"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="gyro.misalignment_sigma" valueReference="103" description="Gyro misalignment, 1 sigma of each angle of eq (6) [sim] gyro.misalignment_sigma_arcsec" causality="parameter" variability="fixed" initial="exact">
      <Real unit="arcsec" min="0" start="20"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="gyro.g_sensitivity_sigma" valueReference="104" description="Gyro g-dependent bias, 1 sigma of each entry [sim] gyro.g_sensitivity_sigma_deg_per_h_per_g" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg/h/g" min="0" start="0.0001"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="gyro.bias_x" valueReference="105" description="Fixed gyro bias added on top of the draw, sensor x [sim] gyro.bias_deg_per_h[0]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg/h" start="0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="gyro.bias_y" valueReference="106" description="Fixed gyro bias added on top of the draw, sensor y [sim] gyro.bias_deg_per_h[1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg/h" start="0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="gyro.bias_z" valueReference="107" description="Fixed gyro bias added on top of the draw, sensor z [sim] gyro.bias_deg_per_h[2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg/h" start="0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="gyro.gm_sigma" valueReference="108" description="Gyro Gauss-Markov bias instability, 1 sigma (0 = off) [sim] gyro.gm_sigma_deg_per_h" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg/h" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="gyro.gm_tau" valueReference="109" description="Gyro Gauss-Markov correlation time [sim] gyro.gm_tau_s" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.001" start="3600"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="accel.bias_sigma" valueReference="110" description="Accelerometer constant bias, 1 sigma per axis (drawn per run) [sim] accel.bias_sigma_ug" causality="parameter" variability="fixed" initial="exact">
      <Real unit="ug" min="0" start="100"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="accel.vrw" valueReference="111" description="Accelerometer velocity random walk [sim] accel.vrw_ug_per_sqrt_hz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="ug/Hz0.5" min="0" start="50"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="accel.scale_factor_sigma" valueReference="112" description="Accelerometer scale factor error, 1 sigma [sim] accel.scale_factor_sigma_ppm" causality="parameter" variability="fixed" initial="exact">
      <Real unit="ppm" min="0" start="30"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="accel.misalignment_sigma" valueReference="113" description="Accelerometer misalignment, 1 sigma of each angle of eq (7) [sim] accel.misalignment_sigma_arcsec" causality="parameter" variability="fixed" initial="exact">
      <Real unit="arcsec" min="0" start="20"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="accel.bias_x" valueReference="114" description="Fixed accelerometer bias added on top of the draw, sensor x [sim] accel.bias_ug[0]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="ug" start="0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="accel.bias_y" valueReference="115" description="Fixed accelerometer bias added on top of the draw, sensor y [sim] accel.bias_ug[1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="ug" start="0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="accel.bias_z" valueReference="116" description="Fixed accelerometer bias added on top of the draw, sensor z [sim] accel.bias_ug[2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="ug" start="0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="accel.gm_sigma" valueReference="117" description="Accelerometer Gauss-Markov bias instability, 1 sigma (0 = off) [sim] accel.gm_sigma_ug" causality="parameter" variability="fixed" initial="exact">
      <Real unit="ug" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="accel.gm_tau" valueReference="118" description="Accelerometer Gauss-Markov correlation time [sim] accel.gm_tau_s" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.001" start="3600"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="gyro.scale_factor_x" valueReference="160" description="Fixed gyro scale factor residual added on top of the draw, sensor x (diagonal of S_g) [sim] gyro.scale_factor_ppm[0]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="ppm" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="gyro.scale_factor_y" valueReference="161" description="Fixed gyro scale factor residual added on top of the draw, sensor y (diagonal of S_g) [sim] gyro.scale_factor_ppm[1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="ppm" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="gyro.scale_factor_z" valueReference="162" description="Fixed gyro scale factor residual added on top of the draw, sensor z (diagonal of S_g) [sim] gyro.scale_factor_ppm[2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="ppm" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="gyro.misalignment_yz" valueReference="163" description="Fixed gyro misalignment beta_yz of eq (6), added on top of the draw [sim] gyro.misalignment_arcsec.yz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="arcsec" min="-20000" max="20000" start="0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="gyro.misalignment_zy" valueReference="164" description="Fixed gyro misalignment beta_zy of eq (6), added on top of the draw [sim] gyro.misalignment_arcsec.zy" causality="parameter" variability="fixed" initial="exact">
      <Real unit="arcsec" min="-20000" max="20000" start="0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="gyro.misalignment_zx" valueReference="165" description="Fixed gyro misalignment beta_zx of eq (6), added on top of the draw [sim] gyro.misalignment_arcsec.zx" causality="parameter" variability="fixed" initial="exact">
      <Real unit="arcsec" min="-20000" max="20000" start="0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="gyro.g_sensitivity_xx" valueReference="166" description="Fixed g-dependent gyro bias K_g, gyro x per g of specific force along x, added on top of the draw [sim] gyro.g_sensitivity_deg_per_h_per_g[0][0]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg/h/g" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="gyro.g_sensitivity_xy" valueReference="167" description="Fixed g-dependent gyro bias K_g, gyro x per g of specific force along y, added on top of the draw [sim] gyro.g_sensitivity_deg_per_h_per_g[0][1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg/h/g" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="gyro.g_sensitivity_xz" valueReference="168" description="Fixed g-dependent gyro bias K_g, gyro x per g of specific force along z, added on top of the draw [sim] gyro.g_sensitivity_deg_per_h_per_g[0][2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg/h/g" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="gyro.g_sensitivity_yx" valueReference="169" description="Fixed g-dependent gyro bias K_g, gyro y per g of specific force along x, added on top of the draw [sim] gyro.g_sensitivity_deg_per_h_per_g[1][0]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg/h/g" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="gyro.g_sensitivity_yy" valueReference="170" description="Fixed g-dependent gyro bias K_g, gyro y per g of specific force along y, added on top of the draw [sim] gyro.g_sensitivity_deg_per_h_per_g[1][1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg/h/g" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="gyro.g_sensitivity_yz" valueReference="171" description="Fixed g-dependent gyro bias K_g, gyro y per g of specific force along z, added on top of the draw [sim] gyro.g_sensitivity_deg_per_h_per_g[1][2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg/h/g" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="gyro.g_sensitivity_zx" valueReference="172" description="Fixed g-dependent gyro bias K_g, gyro z per g of specific force along x, added on top of the draw [sim] gyro.g_sensitivity_deg_per_h_per_g[2][0]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg/h/g" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="gyro.g_sensitivity_zy" valueReference="173" description="Fixed g-dependent gyro bias K_g, gyro z per g of specific force along y, added on top of the draw [sim] gyro.g_sensitivity_deg_per_h_per_g[2][1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg/h/g" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="gyro.g_sensitivity_zz" valueReference="174" description="Fixed g-dependent gyro bias K_g, gyro z per g of specific force along z, added on top of the draw [sim] gyro.g_sensitivity_deg_per_h_per_g[2][2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg/h/g" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="accel.scale_factor_x" valueReference="175" description="Fixed accelerometer scale factor residual added on top of the draw, sensor x (diagonal of S_a) [sim] accel.scale_factor_ppm[0]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="ppm" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="accel.scale_factor_y" valueReference="176" description="Fixed accelerometer scale factor residual added on top of the draw, sensor y (diagonal of S_a) [sim] accel.scale_factor_ppm[1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="ppm" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="accel.scale_factor_z" valueReference="177" description="Fixed accelerometer scale factor residual added on top of the draw, sensor z (diagonal of S_a) [sim] accel.scale_factor_ppm[2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="ppm" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="accel.misalignment_xz" valueReference="178" description="Fixed accelerometer misalignment eta_xz of eq (7), added on top of the draw [sim] accel.misalignment_arcsec.xz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="arcsec" min="-20000" max="20000" start="0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="accel.misalignment_xy" valueReference="179" description="Fixed accelerometer misalignment eta_xy of eq (7), added on top of the draw [sim] accel.misalignment_arcsec.xy" causality="parameter" variability="fixed" initial="exact">
      <Real unit="arcsec" min="-20000" max="20000" start="0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="accel.misalignment_yz" valueReference="180" description="Fixed accelerometer misalignment eta_yz of eq (7), added on top of the draw [sim] accel.misalignment_arcsec.yz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="arcsec" min="-20000" max="20000" start="0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="accel.misalignment_yx" valueReference="181" description="Fixed accelerometer misalignment eta_yx of eq (7), added on top of the draw [sim] accel.misalignment_arcsec.yx" causality="parameter" variability="fixed" initial="exact">
      <Real unit="arcsec" min="-20000" max="20000" start="0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="accel.misalignment_zy" valueReference="182" description="Fixed accelerometer misalignment eta_zy of eq (7), added on top of the draw [sim] accel.misalignment_arcsec.zy" causality="parameter" variability="fixed" initial="exact">
      <Real unit="arcsec" min="-20000" max="20000" start="0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="accel.misalignment_zx" valueReference="183" description="Fixed accelerometer misalignment eta_zx of eq (7), added on top of the draw [sim] accel.misalignment_arcsec.zx" causality="parameter" variability="fixed" initial="exact">
      <Real unit="arcsec" min="-20000" max="20000" start="0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="imu.rate" valueReference="119" description="IMU output rate [sim] imu_rate_hz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="1" max="100000" start="200"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="turntable.scheme" valueReference="120" description="Rotation scheme [sim] turntable.scheme: none = 0, single_axis_4 = 1, dual_axis_16 = 2" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="2"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="turntable.rate" valueReference="121" description="Gimbal rotation rate [sim] turntable.rate_deg_per_s" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg/s" min="0.001" start="10"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="turntable.accel" valueReference="122" description="Gimbal rotation acceleration [sim] turntable.accel_deg_per_s2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg/s2" min="0.001" start="10"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="turntable.dwell" valueReference="123" description="Dwell after each rotation [sim] turntable.dwell_s" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="180"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="turntable.encoder_noise" valueReference="124" description="Encoder angle noise, 1 sigma [sim] turntable.encoder_noise_arcsec" causality="parameter" variability="fixed" initial="exact">
      <Real unit="arcsec" min="0" start="18"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="align.error_east" valueReference="125" description="Initial attitude error phi_E [sim] align.error_east_arcmin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="arcmin" start="0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="align.error_north" valueReference="126" description="Initial attitude error phi_N [sim] align.error_north_arcmin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="arcmin" start="0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="align.error_up" valueReference="127" description="Initial attitude error phi_U [sim] align.error_up_arcmin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="arcmin" start="0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="damping.enabled" valueReference="128" description="Horizontal velocity damping on/off [sim] damping.enabled" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="damping.ratio" valueReference="129" description="Damping ratio zeta [sim] damping.ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="5" start="0.707"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="damping.log_scale_factor" valueReference="130" description="Scale factor error of the internal velocity reference (log) [sim] damping.log.scale_factor_ppm" causality="parameter" variability="fixed" initial="exact">
      <Real unit="ppm" start="0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="damping.log_bias_east" valueReference="131" description="Bias of the internal velocity reference, east [sim] damping.log.bias_east_mps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="damping.log_bias_north" valueReference="132" description="Bias of the internal velocity reference, north [sim] damping.log.bias_north_mps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="damping.log_noise" valueReference="133" description="White noise of the internal velocity reference, 1 sigma per tick [sim] damping.log.noise_mps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="damping.height_noise" valueReference="134" description="Height reference noise, 1 sigma per tick [sim] damping.height_noise_m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="damping.vertical_time_constant" valueReference="135" description="Time constant of the vertical-channel loop [sim] damping.vertical_time_constant_s" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="10" start="100"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="damping.vertical_mode" valueReference="198" description="Vertical channel [sim] damping.vertical_mode: loop = 0, hold = 1, free = 2" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="reset.method" valueReference="136" description="Position reset method [sim] reset.method: none = 0, conventional = 1, tpr = 2, tpr_lag = 3, tpr_ls = 4, kalman = 5" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="reset.t1" valueReference="137" description="First scheduled fix (0 = none) [sim] reset.fix_times_h[0]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="h" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="reset.t2" valueReference="138" description="Second scheduled fix (0 = none) [sim] reset.fix_times_h[1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="h" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="reset.t3" valueReference="184" description="Scheduled fix 3 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="h" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="reset.t4" valueReference="185" description="Scheduled fix 4 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[3]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="h" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="reset.t5" valueReference="186" description="Scheduled fix 5 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[4]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="h" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="reset.t6" valueReference="187" description="Scheduled fix 6 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[5]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="h" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="reset.t7" valueReference="188" description="Scheduled fix 7 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[6]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="h" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="reset.t8" valueReference="189" description="Scheduled fix 8 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[7]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="h" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="reset.t9" valueReference="190" description="Scheduled fix 9 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[8]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="h" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="reset.t10" valueReference="191" description="Scheduled fix 10 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[9]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="h" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="reset.t11" valueReference="192" description="Scheduled fix 11 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[10]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="h" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="reset.t12" valueReference="193" description="Scheduled fix 12 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[11]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="h" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="reset.t13" valueReference="194" description="Scheduled fix 13 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[12]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="h" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="reset.t14" valueReference="195" description="Scheduled fix 14 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[13]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="h" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="reset.t15" valueReference="196" description="Scheduled fix 15 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[14]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="h" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="reset.t16" valueReference="197" description="Scheduled fix 16 (0 = none; the nonzero reset.t* in order are the fix times) [sim] reset.fix_times_h[15]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="h" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="fix.noise" valueReference="139" description="Horizontal noise of the scheduled fixes, 1 sigma per axis [sim] reset.fix_noise_m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="seed" valueReference="140" description="Seed of every random stream [sim] seed" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" start="1"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="metrics.t2" valueReference="147" description="Second fix time t2 of the metrics.* outputs (0 = the second scheduled fix reset.t*; set it for external fixes)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="h" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="metrics.window" valueReference="148" description="Window W after t2 of metrics.max_radial_window (the paper's 51 h)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="h" min="0" start="51"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="plausibility.speed_warn" valueReference="141" description="Ground speed of the truth inputs above which fmi2Warning is returned (once per episode) [sim] plausibility.speed_warn_mps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.001" start="100"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="plausibility.speed_max" valueReference="142" description="Ground speed of the truth inputs above which fmi2DoStep fails [sim] plausibility.speed_max_mps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.001" start="400"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="plausibility.accel_warn" valueReference="143" description="Acceleration implied by the velocity inputs over a step, warning bound [sim] plausibility.accel_warn_mps2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.001" start="20"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="plausibility.accel_max" valueReference="144" description="Acceleration implied by the velocity inputs over a step, error bound [sim] plausibility.accel_max_mps2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.001" start="100"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="plausibility.jump_warn" valueReference="145" description="Distance of the truth inputs from the internal truth, warning bound [sim] plausibility.jump_warn_m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" start="100"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="plausibility.jump_max" valueReference="146" description="Distance of the truth inputs from the internal truth, error bound (inputs not connected at initialization?) [sim] plausibility.jump_max_m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" start="10000"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="ins.latitude" valueReference="200" description="INS latitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="ins.longitude" valueReference="201" description="INS longitude in [-180, 180)" causality="output" variability="continuous" initial="calculated">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="ins.height" valueReference="202" description="INS height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="ins.v_east" valueReference="203" description="INS velocity, east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="ins.v_north" valueReference="204" description="INS velocity, north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="ins.v_up" valueReference="205" description="INS velocity, up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="ins.roll" valueReference="206" description="INS vehicle roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="ins.pitch" valueReference="207" description="INS vehicle pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="ins.heading" valueReference="208" description="INS vehicle heading in [0, 360)" causality="output" variability="continuous" initial="calculated">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="error.north" valueReference="210" description="Position error north (INS - truth)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="error.east" valueReference="211" description="Position error east (INS - truth)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="error.up" valueReference="233" description="Height error (INS - truth)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="error.radial" valueReference="212" description="Horizontal radial position error" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="error.delta_latitude" valueReference="234" description="Latitude error delta-L (INS - truth)" causality="output" variability="continuous" initial="calculated">
      <Real unit="arcmin"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="error.delta_longitude" valueReference="235" description="Longitude error delta-lambda (INS - truth)" causality="output" variability="continuous" initial="calculated">
      <Real unit="arcmin"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="error.phi_east" valueReference="213" description="Attitude error phi_E" causality="output" variability="continuous" initial="calculated">
      <Real unit="arcmin"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="error.phi_north" valueReference="214" description="Attitude error phi_N" causality="output" variability="continuous" initial="calculated">
      <Real unit="arcmin"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="error.phi_up" valueReference="215" description="Attitude error phi_U (&gt; 0: INS heading too large)" causality="output" variability="continuous" initial="calculated">
      <Real unit="arcmin"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="error.psi_east" valueReference="236" description="Psi-angle error psi_E = phi_E - delta-theta_E (eq 8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="arcmin"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="error.psi_north" valueReference="237" description="Psi-angle error psi_N = phi_N - delta-theta_N (eq 8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="arcmin"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="error.psi_up" valueReference="216" description="Psi-angle error psi_U = phi_U - delta-theta_U" causality="output" variability="continuous" initial="calculated">
      <Real unit="arcmin"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="error.roll" valueReference="238" description="Vehicle roll error, INS - truth (wrapped to [-180, 180) deg)" causality="output" variability="continuous" initial="calculated">
      <Real unit="arcmin"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="error.pitch" valueReference="239" description="Vehicle pitch error, INS - truth" causality="output" variability="continuous" initial="calculated">
      <Real unit="arcmin"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="error.heading" valueReference="217" description="Vehicle heading error, INS - truth" causality="output" variability="continuous" initial="calculated">
      <Real unit="arcmin"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="error.v_east" valueReference="218" description="Velocity error east (INS - truth)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="error.v_north" valueReference="219" description="Velocity error north (INS - truth)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="error.v_up" valueReference="240" description="Velocity error up (INS - truth)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="turntable.inner" valueReference="220" description="Inner (azimuth) gimbal angle, encoder reading" causality="output" variability="continuous" initial="calculated">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="turntable.outer" valueReference="221" description="Outer (roll) gimbal angle, encoder reading" causality="output" variability="continuous" initial="calculated">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="turntable.position" valueReference="222" description="Index of the current scheme position" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="tpr.azimuth_estimate" valueReference="223" description="TPR azimuth error estimate of the last reset pair (0 before the first)" causality="output" variability="continuous" initial="calculated">
      <Real unit="arcmin"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="reset.count" valueReference="224" description="Number of position resets applied" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="reset.last_time" valueReference="225" description="Time of the last reset (-1 before the first)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="truth.tracking_error" valueReference="226" description="Distance of the internal truth from the truth inputs at the start of the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="imu.gyro_x" valueReference="227" description="Mean measured angular rate over the last step, sensor x" causality="output" variability="continuous" initial="calculated">
      <Real unit="deg/h"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="imu.gyro_y" valueReference="228" description="Mean measured angular rate over the last step, sensor y" causality="output" variability="continuous" initial="calculated">
      <Real unit="deg/h"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="imu.gyro_z" valueReference="229" description="Mean measured angular rate over the last step, sensor z" causality="output" variability="continuous" initial="calculated">
      <Real unit="deg/h"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="imu.accel_x" valueReference="230" description="Mean measured specific force over the last step, sensor x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="imu.accel_y" valueReference="231" description="Mean measured specific force over the last step, sensor y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="imu.accel_z" valueReference="232" description="Mean measured specific force over the last step, sensor z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="nav.x" valueReference="250" description="INS position in the local frame of truth.frame: local_ned north; local_enu and geodetic east (from origin.*; geodetic: from the start point)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="nav.y" valueReference="251" description="INS position in the local frame: local_ned east; local_enu and geodetic north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="nav.z" valueReference="252" description="INS position in the local frame: local_ned down; local_enu and geodetic up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="nav.roll" valueReference="253" description="INS roll in the local frame (Z-Y-X Euler angles of an FRD body in NED, of an FLU body in ENU)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="nav.pitch" valueReference="254" description="INS pitch in the local frame (NED: nose up positive; ENU, FLU body: nose down positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="nav.yaw" valueReference="255" description="INS yaw in the local frame in (-pi, pi] (NED: clockwise from north; ENU: counter-clockwise from east)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="nav.vx" valueReference="256" description="INS velocity along the local x axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="nav.vy" valueReference="257" description="INS velocity along the local y axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="nav.vz" valueReference="258" description="INS velocity along the local z axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="metrics.phi_up_before_t2" valueReference="300" description="phi_U at the last communication point before t2 (drins::metrics)" causality="output" variability="continuous" initial="calculated">
      <Real unit="arcmin"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="metrics.phi_up_after_t2" valueReference="301" description="phi_U at the first communication point at or after t2: the residual azimuth error (0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="arcmin"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="metrics.max_radial_window" valueReference="302" description="Max radial error over t2 &lt;= t &lt;= t2 + metrics.window" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="metrics.max_radial_after_t2" valueReference="303" description="Max radial error over t &gt;= t2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="metrics.rms_radial_after_t2" valueReference="304" description="RMS radial error over the communication points t &gt;= t2 (0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="status" valueReference="990" description="Health of the instance, readable in every state (Error included): 0 ok, 1 a call returned a warning since instantiation or reset (the last one in status.message), 2 a call failed and the instance is in Error (why in status.message)" causality="output" variability="discrete" initial="calculated">
      <Integer min="0" max="2"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="status.message" valueReference="991" description="The message of the call that put the instance in Error (status 2), else of the last warning (status 1), else empty" causality="output" variability="discrete" initial="calculated">
      <String/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
