//! [`export_fmi3!`]: every function of the FMI 3.0 header (fmi3Functions.h)
//! as an `extern "C"` function of one FMU.

/// Emits every fmi3* function of fmi3Functions.h for a model type
/// `$model: Fmi3` in a module `fmi3_exports`: Co-Simulation through the
/// shell, the other interface types and capabilities refused (see
/// [`crate::fmi3::fns`]). Invoke it once per cdylib, next to
/// [`crate::export_fmi2!`] (the names do not collide).
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        pub mod fmi3_exports {
            use super::*;
            use std::ffi::c_char;
            use $crate::fmi3::fns;
            use $crate::fmi3::types::*;
            type M = $model;
            type Vr = *const Fmi3ValueReference;

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const c_char {
                fns::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                c: Fmi3Instance,
                logging_on: Fmi3Boolean,
                n: usize,
                categories: *const Fmi3String,
            ) -> Fmi3Status {
                fns::set_debug_logging::<M>(c, logging_on, n, categories)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                _name: Fmi3String,
                _token: Fmi3String,
                _resource_path: Fmi3String,
                _visible: Fmi3Boolean,
                _logging_on: Fmi3Boolean,
                env: Fmi3InstanceEnvironment,
                log_message: Option<Fmi3LogMessageCallback>,
            ) -> Fmi3Instance {
                fns::instantiate_other::<M>("fmi3InstantiateModelExchange", "Model Exchange", env, log_message)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                name: Fmi3String,
                token: Fmi3String,
                resource_path: Fmi3String,
                _visible: Fmi3Boolean,
                logging_on: Fmi3Boolean,
                event_mode_used: Fmi3Boolean,
                _early_return_allowed: Fmi3Boolean,
                required: Vr,
                n_required: usize,
                env: Fmi3InstanceEnvironment,
                log_message: Option<Fmi3LogMessageCallback>,
                intermediate_update: Option<Fmi3IntermediateUpdateCallback>,
            ) -> Fmi3Instance {
                fns::instantiate_co_simulation::<M>(
                    name,
                    token,
                    resource_path,
                    logging_on,
                    event_mode_used,
                    required,
                    n_required,
                    env,
                    log_message,
                    intermediate_update,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                _name: Fmi3String,
                _token: Fmi3String,
                _resource_path: Fmi3String,
                _visible: Fmi3Boolean,
                _logging_on: Fmi3Boolean,
                env: Fmi3InstanceEnvironment,
                log_message: Option<Fmi3LogMessageCallback>,
                _clock_update: Option<Fmi3ClockUpdateCallback>,
                _lock_preemption: Option<Fmi3PreemptionCallback>,
                _unlock_preemption: Option<Fmi3PreemptionCallback>,
            ) -> Fmi3Instance {
                fns::instantiate_other::<M>("fmi3InstantiateScheduledExecution", "Scheduled Execution", env, log_message)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(c: Fmi3Instance) {
                fns::free_instance::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                c: Fmi3Instance,
                _tolerance_defined: Fmi3Boolean,
                _tolerance: f64,
                start_time: f64,
                stop_time_defined: Fmi3Boolean,
                stop_time: f64,
            ) -> Fmi3Status {
                fns::enter_initialization_mode::<M>(c, start_time, stop_time_defined, stop_time)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(c: Fmi3Instance) -> Fmi3Status {
                fns::exit_initialization_mode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterEventMode(c: Fmi3Instance) -> Fmi3Status {
                fns::enter_event_mode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Terminate(c: Fmi3Instance) -> Fmi3Status {
                fns::terminate::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Reset(c: Fmi3Instance) -> Fmi3Status {
                fns::reset::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat32(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *mut Fmi3Float32,
                n_values: usize,
            ) -> Fmi3Status {
                fns::get_values::<M, Fmi3Float32>(c, "fmi3GetFloat32", "Float32", vr, n_vr, values, n_values, |x| x as f32)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat64(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *mut Fmi3Float64,
                n_values: usize,
            ) -> Fmi3Status {
                fns::get_values::<M, Fmi3Float64>(c, "fmi3GetFloat64", "Float64", vr, n_vr, values, n_values, |x| x)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt8(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *mut Fmi3Int8,
                n_values: usize,
            ) -> Fmi3Status {
                fns::get_values::<M, Fmi3Int8>(c, "fmi3GetInt8", "Int8", vr, n_vr, values, n_values, |x| x as i8)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt8(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *mut Fmi3UInt8,
                n_values: usize,
            ) -> Fmi3Status {
                fns::get_values::<M, Fmi3UInt8>(c, "fmi3GetUInt8", "UInt8", vr, n_vr, values, n_values, |x| x as u8)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt16(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *mut Fmi3Int16,
                n_values: usize,
            ) -> Fmi3Status {
                fns::get_values::<M, Fmi3Int16>(c, "fmi3GetInt16", "Int16", vr, n_vr, values, n_values, |x| x as i16)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt16(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *mut Fmi3UInt16,
                n_values: usize,
            ) -> Fmi3Status {
                fns::get_values::<M, Fmi3UInt16>(c, "fmi3GetUInt16", "UInt16", vr, n_vr, values, n_values, |x| x as u16)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt32(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *mut Fmi3Int32,
                n_values: usize,
            ) -> Fmi3Status {
                fns::get_values::<M, Fmi3Int32>(c, "fmi3GetInt32", "Int32", vr, n_vr, values, n_values, |x| x as i32)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt32(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *mut Fmi3UInt32,
                n_values: usize,
            ) -> Fmi3Status {
                fns::get_values::<M, Fmi3UInt32>(c, "fmi3GetUInt32", "UInt32", vr, n_vr, values, n_values, |x| x as u32)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt64(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *mut Fmi3Int64,
                n_values: usize,
            ) -> Fmi3Status {
                fns::get_values::<M, Fmi3Int64>(c, "fmi3GetInt64", "Int64", vr, n_vr, values, n_values, |x| x as i64)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt64(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *mut Fmi3UInt64,
                n_values: usize,
            ) -> Fmi3Status {
                fns::get_values::<M, Fmi3UInt64>(c, "fmi3GetUInt64", "UInt64", vr, n_vr, values, n_values, |x| x as u64)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBoolean(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *mut Fmi3Boolean,
                n_values: usize,
            ) -> Fmi3Status {
                fns::get_values::<M, Fmi3Boolean>(c, "fmi3GetBoolean", "Boolean", vr, n_vr, values, n_values, fns::bool_from)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetString(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *mut Fmi3String,
                n_values: usize,
            ) -> Fmi3Status {
                fns::get_string::<M>(c, vr, n_vr, values, n_values)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                _value_sizes: *mut usize,
                _values: *mut Fmi3Binary,
                n_values: usize,
            ) -> Fmi3Status {
                fns::binary::<M>(c, "fmi3GetBinary", $crate::fmi3::mask::GET, vr, n_vr, n_values)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetClock(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *mut Fmi3Clock,
            ) -> Fmi3Status {
                fns::get_clock::<M>(c, vr, n_vr, values)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat32(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *const Fmi3Float32,
                n_values: usize,
            ) -> Fmi3Status {
                fns::set_values::<M, Fmi3Float32>(c, "fmi3SetFloat32", "Float32", vr, n_vr, values, n_values, |x| x as f64)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat64(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *const Fmi3Float64,
                n_values: usize,
            ) -> Fmi3Status {
                fns::set_values::<M, Fmi3Float64>(c, "fmi3SetFloat64", "Float64", vr, n_vr, values, n_values, |x| x as f64)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt8(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *const Fmi3Int8,
                n_values: usize,
            ) -> Fmi3Status {
                fns::set_values::<M, Fmi3Int8>(c, "fmi3SetInt8", "Int8", vr, n_vr, values, n_values, |x| x as f64)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt8(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *const Fmi3UInt8,
                n_values: usize,
            ) -> Fmi3Status {
                fns::set_values::<M, Fmi3UInt8>(c, "fmi3SetUInt8", "UInt8", vr, n_vr, values, n_values, |x| x as f64)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt16(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *const Fmi3Int16,
                n_values: usize,
            ) -> Fmi3Status {
                fns::set_values::<M, Fmi3Int16>(c, "fmi3SetInt16", "Int16", vr, n_vr, values, n_values, |x| x as f64)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt16(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *const Fmi3UInt16,
                n_values: usize,
            ) -> Fmi3Status {
                fns::set_values::<M, Fmi3UInt16>(c, "fmi3SetUInt16", "UInt16", vr, n_vr, values, n_values, |x| x as f64)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt32(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *const Fmi3Int32,
                n_values: usize,
            ) -> Fmi3Status {
                fns::set_values::<M, Fmi3Int32>(c, "fmi3SetInt32", "Int32", vr, n_vr, values, n_values, |x| x as f64)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt32(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *const Fmi3UInt32,
                n_values: usize,
            ) -> Fmi3Status {
                fns::set_values::<M, Fmi3UInt32>(c, "fmi3SetUInt32", "UInt32", vr, n_vr, values, n_values, |x| x as f64)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt64(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *const Fmi3Int64,
                n_values: usize,
            ) -> Fmi3Status {
                fns::set_values::<M, Fmi3Int64>(c, "fmi3SetInt64", "Int64", vr, n_vr, values, n_values, |x| x as f64)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt64(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *const Fmi3UInt64,
                n_values: usize,
            ) -> Fmi3Status {
                fns::set_values::<M, Fmi3UInt64>(c, "fmi3SetUInt64", "UInt64", vr, n_vr, values, n_values, |x| x as f64)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBoolean(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *const Fmi3Boolean,
                n_values: usize,
            ) -> Fmi3Status {
                fns::set_values::<M, Fmi3Boolean>(c, "fmi3SetBoolean", "Boolean", vr, n_vr, values, n_values, fns::bool_to)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetString(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *const Fmi3String,
                n_values: usize,
            ) -> Fmi3Status {
                fns::set_string::<M>(c, vr, n_vr, values, n_values)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                _value_sizes: *const usize,
                _values: *const Fmi3Binary,
                n_values: usize,
            ) -> Fmi3Status {
                fns::binary::<M>(c, "fmi3SetBinary", $crate::fmi3::mask::SET, vr, n_vr, n_values)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetClock(
                c: Fmi3Instance,
                vr: Vr,
                n_vr: usize,
                values: *const Fmi3Clock,
            ) -> Fmi3Status {
                fns::set_clock::<M>(c, vr, n_vr, values)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
                c: Fmi3Instance,
                _vr: Fmi3ValueReference,
                _n: *mut usize,
            ) -> Fmi3Status {
                fns::not_provided::<M>(c, "fmi3GetNumberOfVariableDependencies", "providesPerElementDependencies = false (the dependencies are in ModelStructure)")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetVariableDependencies(
                c: Fmi3Instance,
                _dependent: Fmi3ValueReference,
                _element_indices_of_dependent: *mut usize,
                _independents: *mut Fmi3ValueReference,
                _element_indices_of_independents: *mut usize,
                _kinds: *mut Fmi3DependencyKind,
                _n: usize,
            ) -> Fmi3Status {
                fns::not_provided::<M>(c, "fmi3GetVariableDependencies", "providesPerElementDependencies = false (the dependencies are in ModelStructure)")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(c: Fmi3Instance, state: *mut Fmi3FmuState) -> Fmi3Status {
                fns::get_fmu_state::<M>(c, state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(c: Fmi3Instance, state: Fmi3FmuState) -> Fmi3Status {
                fns::set_fmu_state::<M>(c, state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(c: Fmi3Instance, state: *mut Fmi3FmuState) -> Fmi3Status {
                fns::free_fmu_state::<M>(c, state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                c: Fmi3Instance,
                state: Fmi3FmuState,
                size: *mut usize,
            ) -> Fmi3Status {
                fns::serialized_fmu_state_size::<M>(c, state, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                c: Fmi3Instance,
                state: Fmi3FmuState,
                bytes: *mut Fmi3Byte,
                size: usize,
            ) -> Fmi3Status {
                fns::serialize_fmu_state::<M>(c, state, bytes, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                c: Fmi3Instance,
                bytes: *const Fmi3Byte,
                size: usize,
                state: *mut Fmi3FmuState,
            ) -> Fmi3Status {
                fns::deserialize_fmu_state::<M>(c, bytes, size, state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                c: Fmi3Instance,
                _unknowns: Vr,
                _n_unknowns: usize,
                _knowns: Vr,
                _n_knowns: usize,
                _seed: *const f64,
                _n_seed: usize,
                _sensitivity: *mut f64,
                _n_sensitivity: usize,
            ) -> Fmi3Status {
                fns::not_provided::<M>(c, "fmi3GetDirectionalDerivative", "providesDirectionalDerivatives = false")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetAdjointDerivative(
                c: Fmi3Instance,
                _unknowns: Vr,
                _n_unknowns: usize,
                _knowns: Vr,
                _n_knowns: usize,
                _seed: *const f64,
                _n_seed: usize,
                _sensitivity: *mut f64,
                _n_sensitivity: usize,
            ) -> Fmi3Status {
                fns::not_provided::<M>(c, "fmi3GetAdjointDerivative", "providesAdjointDerivatives = false")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterConfigurationMode(c: Fmi3Instance) -> Fmi3Status {
                fns::enter_configuration_mode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitConfigurationMode(c: Fmi3Instance) -> Fmi3Status {
                fns::exit_configuration_mode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalDecimal(c: Fmi3Instance, _vr: Vr, _n: usize, _intervals: *mut f64, _qualifiers: *mut Fmi3IntervalQualifier) -> Fmi3Status {
                fns::not_provided::<M>(c, "fmi3GetIntervalDecimal", "no time-based clock (the input clocks are triggered: no interval or shift)")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalFraction(c: Fmi3Instance, _vr: Vr, _n: usize, _counters: *mut u64, _resolutions: *mut u64, _qualifiers: *mut Fmi3IntervalQualifier) -> Fmi3Status {
                fns::not_provided::<M>(c, "fmi3GetIntervalFraction", "no time-based clock (the input clocks are triggered: no interval or shift)")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftDecimal(c: Fmi3Instance, _vr: Vr, _n: usize, _shifts: *mut f64) -> Fmi3Status {
                fns::not_provided::<M>(c, "fmi3GetShiftDecimal", "no time-based clock (the input clocks are triggered: no interval or shift)")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftFraction(c: Fmi3Instance, _vr: Vr, _n: usize, _counters: *mut u64, _resolutions: *mut u64) -> Fmi3Status {
                fns::not_provided::<M>(c, "fmi3GetShiftFraction", "no time-based clock (the input clocks are triggered: no interval or shift)")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalDecimal(c: Fmi3Instance, _vr: Vr, _n: usize, _intervals: *const f64) -> Fmi3Status {
                fns::not_provided::<M>(c, "fmi3SetIntervalDecimal", "no time-based clock (the input clocks are triggered: no interval or shift)")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalFraction(c: Fmi3Instance, _vr: Vr, _n: usize, _counters: *const u64, _resolutions: *const u64) -> Fmi3Status {
                fns::not_provided::<M>(c, "fmi3SetIntervalFraction", "no time-based clock (the input clocks are triggered: no interval or shift)")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftDecimal(c: Fmi3Instance, _vr: Vr, _n: usize, _shifts: *const f64) -> Fmi3Status {
                fns::not_provided::<M>(c, "fmi3SetShiftDecimal", "no time-based clock (the input clocks are triggered: no interval or shift)")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftFraction(c: Fmi3Instance, _vr: Vr, _n: usize, _counters: *const u64, _resolutions: *const u64) -> Fmi3Status {
                fns::not_provided::<M>(c, "fmi3SetShiftFraction", "no time-based clock (the input clocks are triggered: no interval or shift)")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(c: Fmi3Instance) -> Fmi3Status {
                fns::evaluate_discrete_states::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                c: Fmi3Instance,
                discrete_states_need_update: *mut Fmi3Boolean,
                terminate_simulation: *mut Fmi3Boolean,
                nominals_changed: *mut Fmi3Boolean,
                values_changed: *mut Fmi3Boolean,
                next_event_time_defined: *mut Fmi3Boolean,
                next_event_time: *mut f64,
            ) -> Fmi3Status {
                fns::update_discrete_states::<M>(
                    c,
                    discrete_states_need_update,
                    terminate_simulation,
                    nominals_changed,
                    values_changed,
                    next_event_time_defined,
                    next_event_time,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: Fmi3Instance) -> Fmi3Status {
                fns::not_provided::<M>(c, "fmi3EnterContinuousTimeMode", "Model Exchange (this FMU is Co-Simulation only)")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(c: Fmi3Instance, _no_set_prior: Fmi3Boolean, _enter_event_mode: *mut Fmi3Boolean, _terminate: *mut Fmi3Boolean) -> Fmi3Status {
                fns::not_provided::<M>(c, "fmi3CompletedIntegratorStep", "Model Exchange (this FMU is Co-Simulation only)")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetTime(c: Fmi3Instance, _time: f64) -> Fmi3Status {
                fns::not_provided::<M>(c, "fmi3SetTime", "Model Exchange (this FMU is Co-Simulation only)")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetContinuousStates(c: Fmi3Instance, _x: *const f64, _n: usize) -> Fmi3Status {
                fns::not_provided::<M>(c, "fmi3SetContinuousStates", "Model Exchange (this FMU is Co-Simulation only)")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(c: Fmi3Instance, _dx: *mut f64, _n: usize) -> Fmi3Status {
                fns::not_provided::<M>(c, "fmi3GetContinuousStateDerivatives", "Model Exchange (this FMU is Co-Simulation only)")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetEventIndicators(c: Fmi3Instance, _z: *mut f64, _n: usize) -> Fmi3Status {
                fns::not_provided::<M>(c, "fmi3GetEventIndicators", "Model Exchange (this FMU is Co-Simulation only)")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStates(c: Fmi3Instance, _x: *mut f64, _n: usize) -> Fmi3Status {
                fns::not_provided::<M>(c, "fmi3GetContinuousStates", "Model Exchange (this FMU is Co-Simulation only)")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(c: Fmi3Instance, _nominals: *mut f64, _n: usize) -> Fmi3Status {
                fns::not_provided::<M>(c, "fmi3GetNominalsOfContinuousStates", "Model Exchange (this FMU is Co-Simulation only)")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(c: Fmi3Instance, _n: *mut usize) -> Fmi3Status {
                fns::not_provided::<M>(c, "fmi3GetNumberOfEventIndicators", "Model Exchange (this FMU is Co-Simulation only)")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(c: Fmi3Instance, _n: *mut usize) -> Fmi3Status {
                fns::not_provided::<M>(c, "fmi3GetNumberOfContinuousStates", "Model Exchange (this FMU is Co-Simulation only)")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterStepMode(c: Fmi3Instance) -> Fmi3Status {
                fns::enter_step_mode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                c: Fmi3Instance,
                _vr: Vr,
                n_vr: usize,
                _orders: *const Fmi3Int32,
                _values: *mut f64,
                _n_values: usize,
            ) -> Fmi3Status {
                fns::get_output_derivatives::<M>(c, n_vr)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                c: Fmi3Instance,
                t: f64,
                h: f64,
                _no_set_fmu_state_prior: Fmi3Boolean,
                event_handling_needed: *mut Fmi3Boolean,
                terminate_simulation: *mut Fmi3Boolean,
                early_return: *mut Fmi3Boolean,
                last_successful_time: *mut f64,
            ) -> Fmi3Status {
                fns::do_step::<M>(
                    c,
                    t,
                    h,
                    event_handling_needed,
                    terminate_simulation,
                    early_return,
                    last_successful_time,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ActivateModelPartition(
                c: Fmi3Instance,
                _clock: Fmi3ValueReference,
                _time: f64,
            ) -> Fmi3Status {
                fns::not_provided::<M>(c, "fmi3ActivateModelPartition", "Scheduled Execution (this FMU is Co-Simulation only)")
            }
        }
    };
}
