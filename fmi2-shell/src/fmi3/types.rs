//! Hand-written FMI 3.0 C types (fmi3PlatformTypes.h / fmi3FunctionTypes.h)
//! and the callbacks of fmi3InstantiateCoSimulation. fmi3Boolean and
//! fmi3Clock are C `bool` (one byte); they cross the boundary as `u8`, so a
//! byte other than 0 or 1 from a master is read as true instead of being an
//! invalid Rust `bool`.

use crate::component::c_message;
use std::ffi::{c_char, c_void, CString};

pub use crate::types::Status as Fmi3Status;

pub type Fmi3Instance = *mut c_void;
pub type Fmi3InstanceEnvironment = *mut c_void;
pub type Fmi3FmuState = *mut c_void;
pub type Fmi3ValueReference = u32;
pub type Fmi3Float32 = f32;
pub type Fmi3Float64 = f64;
pub type Fmi3Int8 = i8;
pub type Fmi3UInt8 = u8;
pub type Fmi3Int16 = i16;
pub type Fmi3UInt16 = u16;
pub type Fmi3Int32 = i32;
pub type Fmi3UInt32 = u32;
pub type Fmi3Int64 = i64;
pub type Fmi3UInt64 = u64;
/// C `bool`, read as `u8` (see the module docs).
pub type Fmi3Boolean = u8;
pub type Fmi3Char = c_char;
pub type Fmi3String = *const c_char;
pub type Fmi3Byte = u8;
pub type Fmi3Binary = *const u8;
/// C `bool`, read as `u8`.
pub type Fmi3Clock = u8;

pub const FMI3_TRUE: Fmi3Boolean = 1;
pub const FMI3_FALSE: Fmi3Boolean = 0;

/// fmi3DependencyKind.
pub type Fmi3DependencyKind = i32;
/// fmi3IntervalQualifier.
pub type Fmi3IntervalQualifier = i32;

/// fmi3LogMessageCallback.
pub type Fmi3LogMessageCallback =
    unsafe extern "C" fn(Fmi3InstanceEnvironment, Fmi3Status, Fmi3String, Fmi3String);

/// fmi3IntermediateUpdateCallback.
pub type Fmi3IntermediateUpdateCallback = unsafe extern "C" fn(
    Fmi3InstanceEnvironment,
    Fmi3Float64,
    Fmi3Boolean,
    Fmi3Boolean,
    Fmi3Boolean,
    Fmi3Boolean,
    *mut Fmi3Boolean,
    *mut Fmi3Float64,
);

/// fmi3ClockUpdateCallback (Scheduled Execution, not provided).
pub type Fmi3ClockUpdateCallback = unsafe extern "C" fn(Fmi3InstanceEnvironment);
/// fmi3LockPreemptionCallback / fmi3UnlockPreemptionCallback (Scheduled Execution).
pub type Fmi3PreemptionCallback = unsafe extern "C" fn();

/// The callbacks of an FMI 3.0 Co-Simulation instance.
#[derive(Clone, Copy)]
pub struct Fmi3Callbacks {
    pub environment: Fmi3InstanceEnvironment,
    pub log_message: Option<Fmi3LogMessageCallback>,
    pub intermediate_update: Option<Fmi3IntermediateUpdateCallback>,
}

impl Fmi3Callbacks {
    /// Calls logMessage(env, status, category, message); nothing if it is NULL.
    pub(crate) unsafe fn emit(&self, status: Fmi3Status, category: &CString, msg: &str) {
        if let Some(log) = self.log_message {
            let m = c_message(msg);
            log(self.environment, status, category.as_ptr(), m.as_ptr());
        }
    }
}
