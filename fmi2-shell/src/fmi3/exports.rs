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
            $crate::__fmi3_nullary! {
                fmi3ExitInitializationMode => exit_initialization_mode,
                fmi3EnterEventMode => enter_event_mode,
                fmi3Terminate => terminate,
                fmi3Reset => reset,
                fmi3EnterConfigurationMode => enter_configuration_mode,
                fmi3ExitConfigurationMode => exit_configuration_mode,
                fmi3EvaluateDiscreteStates => evaluate_discrete_states,
                fmi3EnterStepMode => enter_step_mode
            }
            $crate::__fmi3_get_set! {
                (Float32, fmi3GetFloat32, fmi3SetFloat32, Fmi3Float32, |x| x as f32, |x| x as f64),
                (Float64, fmi3GetFloat64, fmi3SetFloat64, Fmi3Float64, |x| x, |x| x),
                (Int8, fmi3GetInt8, fmi3SetInt8, Fmi3Int8, |x| x as i8, |x| x as f64),
                (UInt8, fmi3GetUInt8, fmi3SetUInt8, Fmi3UInt8, |x| x as u8, |x| x as f64),
                (Int16, fmi3GetInt16, fmi3SetInt16, Fmi3Int16, |x| x as i16, |x| x as f64),
                (UInt16, fmi3GetUInt16, fmi3SetUInt16, Fmi3UInt16, |x| x as u16, |x| x as f64),
                (Int32, fmi3GetInt32, fmi3SetInt32, Fmi3Int32, |x| x as i32, |x| x as f64),
                (UInt32, fmi3GetUInt32, fmi3SetUInt32, Fmi3UInt32, |x| x as u32, |x| x as f64),
                (Int64, fmi3GetInt64, fmi3SetInt64, Fmi3Int64, |x| x as i64, |x| x as f64),
                (UInt64, fmi3GetUInt64, fmi3SetUInt64, Fmi3UInt64, |x| x as u64, |x| x as f64),
                (Boolean, fmi3GetBoolean, fmi3SetBoolean, Fmi3Boolean, fns::bool_from, fns::bool_to)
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
            $crate::__fmi3_refused! {
                "providesPerElementDependencies = false (the dependencies are in ModelStructure)";
                fmi3GetNumberOfVariableDependencies(_vr: Fmi3ValueReference, _n: *mut usize),
                fmi3GetVariableDependencies(_dependent: Fmi3ValueReference, _element_indices_of_dependent: *mut usize, _independents: *mut Fmi3ValueReference, _element_indices_of_independents: *mut usize, _kinds: *mut Fmi3DependencyKind, _n: usize)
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
            $crate::__fmi3_refused! {
                "providesDirectionalDerivatives = false";
                fmi3GetDirectionalDerivative(_unknowns: Vr, _n_unknowns: usize, _knowns: Vr, _n_knowns: usize, _seed: *const f64, _n_seed: usize, _sensitivity: *mut f64, _n_sensitivity: usize)
            }
            $crate::__fmi3_refused! {
                "providesAdjointDerivatives = false";
                fmi3GetAdjointDerivative(_unknowns: Vr, _n_unknowns: usize, _knowns: Vr, _n_knowns: usize, _seed: *const f64, _n_seed: usize, _sensitivity: *mut f64, _n_sensitivity: usize)
            }
            $crate::__fmi3_refused! {
                "no time-based clock (the input clocks are triggered: no interval or shift)";
                fmi3GetIntervalDecimal(_vr: Vr, _n: usize, _intervals: *mut f64, _qualifiers: *mut Fmi3IntervalQualifier),
                fmi3GetIntervalFraction(_vr: Vr, _n: usize, _counters: *mut u64, _resolutions: *mut u64, _qualifiers: *mut Fmi3IntervalQualifier),
                fmi3GetShiftDecimal(_vr: Vr, _n: usize, _shifts: *mut f64),
                fmi3GetShiftFraction(_vr: Vr, _n: usize, _counters: *mut u64, _resolutions: *mut u64),
                fmi3SetIntervalDecimal(_vr: Vr, _n: usize, _intervals: *const f64),
                fmi3SetIntervalFraction(_vr: Vr, _n: usize, _counters: *const u64, _resolutions: *const u64),
                fmi3SetShiftDecimal(_vr: Vr, _n: usize, _shifts: *const f64),
                fmi3SetShiftFraction(_vr: Vr, _n: usize, _counters: *const u64, _resolutions: *const u64)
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
            $crate::__fmi3_refused! {
                "Model Exchange (this FMU is Co-Simulation only)";
                fmi3EnterContinuousTimeMode(),
                fmi3CompletedIntegratorStep(_no_set_prior: Fmi3Boolean, _enter_event_mode: *mut Fmi3Boolean, _terminate: *mut Fmi3Boolean),
                fmi3SetTime(_time: f64),
                fmi3SetContinuousStates(_x: *const f64, _n: usize),
                fmi3GetContinuousStateDerivatives(_dx: *mut f64, _n: usize),
                fmi3GetEventIndicators(_z: *mut f64, _n: usize),
                fmi3GetContinuousStates(_x: *mut f64, _n: usize),
                fmi3GetNominalsOfContinuousStates(_nominals: *mut f64, _n: usize),
                fmi3GetNumberOfEventIndicators(_n: *mut usize),
                fmi3GetNumberOfContinuousStates(_n: *mut usize)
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
            $crate::__fmi3_refused! {
                "Scheduled Execution (this FMU is Co-Simulation only)";
                fmi3ActivateModelPartition(_clock: Fmi3ValueReference, _time: f64)
            }
        }
    };
}

/// The fmi3Get{T} and fmi3Set{T} exports of the numeric types (inside [`export_fmi3!`]).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_get_set {
    ($(($ty:ident, $get:ident, $set:ident, $cty:ty, $from:expr, $to:expr)),* $(,)?) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $get(
                c: Fmi3Instance,
                vr: *const Fmi3ValueReference,
                n_vr: usize,
                values: *mut $cty,
                n_values: usize,
            ) -> Fmi3Status {
                fns::get_values::<M, $cty>(c, stringify!($get), stringify!($ty), vr, n_vr, values, n_values, $from)
            }
            #[no_mangle]
            pub unsafe extern "C" fn $set(
                c: Fmi3Instance,
                vr: *const Fmi3ValueReference,
                n_vr: usize,
                values: *const $cty,
                n_values: usize,
            ) -> Fmi3Status {
                fns::set_values::<M, $cty>(c, stringify!($set), stringify!($ty), vr, n_vr, values, n_values, $to)
            }
        )*
    };
}

/// Exports that refuse with one log line `<name>: not supported: <why>` (inside [`export_fmi3!`]).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_refused {
    ($why:expr; $($name:ident($($arg:ident: $ty:ty),*)),* $(,)?) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $name(c: Fmi3Instance, $($arg: $ty),*) -> Fmi3Status {
                fns::not_provided::<M>(c, stringify!($name), $why)
            }
        )*
    };
}

/// Exports `name(instance) -> status` calling `fns::body` (inside [`export_fmi3!`]).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_nullary {
    ($($name:ident => $body:ident),* $(,)?) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $name(c: Fmi3Instance) -> Fmi3Status {
                fns::$body::<M>(c)
            }
        )*
    };
}
