//! The six FMU-state functions, for both versions: one body each, with the
//! function names and the mask of the version ([`StateFns`]). An FMU state
//! pointer points to a [`Handle`]: a tag, the GUID or instantiationToken of
//! the instance that made it, and a [`Snapshot`]; a pointer whose tag or id
//! is not this instance's is refused before its contents are trusted.

use super::{call, ok, slice, slice_mut};
use crate::fmu_state::Snapshot;
use crate::lifecycle::mask;
use crate::model::Model;
use crate::types::*;
use std::ffi::c_void;

/// The names of the six functions and their allowed-state mask in one version.
pub struct StateFns {
    pub get: &'static str,
    pub set: &'static str,
    pub free: &'static str,
    pub size: &'static str,
    pub serialize: &'static str,
    pub deserialize: &'static str,
    pub mask: u32,
}

/// FMI 2.0's names.
pub const FMI2_STATE_FNS: StateFns = StateFns {
    get: "fmi2GetFMUstate",
    set: "fmi2SetFMUstate",
    free: "fmi2FreeFMUstate",
    size: "fmi2SerializedFMUstateSize",
    serialize: "fmi2SerializeFMUstate",
    deserialize: "fmi2DeSerializeFMUstate",
    mask: mask::STATE,
};

/// What an FMU state pointer points to. `repr(C)`: the tag is at offset 0
/// for every model, so a foreign pointer is recognised by reading the tag alone.
#[repr(C)]
struct Handle<M: Model> {
    tag: u64,
    id: &'static str,
    snap: Snapshot<M>,
}
const TAG: u64 = 0x4452_494e_5353_5441; // "DRINSSTA"

unsafe fn handle<'a, M: Model>(
    s: *mut c_void,
    id: &str,
    f: &StateFns,
) -> Result<&'a mut Handle<M>, String> {
    if s.is_null() {
        return Err(format!(
            "FMUstate expected a state from {} but was NULL",
            f.get
        ));
    }
    // The tag is the first field of every Handle: read it before trusting the type.
    if *(s as *const u64) != TAG {
        return Err("FMUstate expected a state of this FMU but was a foreign pointer".into());
    }
    let h = &mut *(s as *mut Handle<M>);
    if h.id != id {
        return Err(
            "FMUstate expected a state of this FMU but was one of another model or FMI version"
                .into(),
        );
    }
    Ok(h)
}

/// Stores `snap` in `*state`: a new handle if it is NULL, else the handle it points to.
unsafe fn store<M: Model>(
    state: *mut *mut c_void,
    snap: Snapshot<M>,
    f: &StateFns,
) -> Result<(), String> {
    if (*state).is_null() {
        *state = Box::into_raw(Box::new(Handle {
            tag: TAG,
            id: snap.id(),
            snap,
        })) as *mut c_void;
    } else {
        let id = snap.id();
        handle::<M>(*state, id, f)?.snap = snap;
    }
    Ok(())
}

pub unsafe fn get_fmu_state_as<M: Model>(
    c: *mut c_void,
    state: *mut *mut c_void,
    f: &StateFns,
) -> Status {
    call::<M>(c, f.get, f.mask, |comp| {
        if state.is_null() {
            return Err("FMUstate pointer expected non-NULL but was NULL".into());
        }
        ok(store(state, comp.inst.save()?, f))
    })
}

pub unsafe fn set_fmu_state_as<M: Model>(
    c: *mut c_void,
    state: *mut c_void,
    f: &StateFns,
) -> Status {
    call::<M>(c, f.set, f.mask, |comp| {
        let h = handle::<M>(state, comp.inst.state_id, f)?;
        comp.inst.restore(&h.snap);
        Ok(Status::Ok)
    })
}

pub unsafe fn free_fmu_state_as<M: Model>(
    c: *mut c_void,
    state: *mut *mut c_void,
    f: &StateFns,
) -> Status {
    call::<M>(c, f.free, f.mask, |comp| {
        if state.is_null() || (*state).is_null() {
            return Ok(Status::Ok);
        }
        handle::<M>(*state, comp.inst.state_id, f)?;
        drop(Box::from_raw(*state as *mut Handle<M>));
        *state = std::ptr::null_mut();
        Ok(Status::Ok)
    })
}

pub unsafe fn serialized_fmu_state_size_as<M: Model>(
    c: *mut c_void,
    state: *mut c_void,
    size: *mut usize,
    f: &StateFns,
) -> Status {
    call::<M>(c, f.size, f.mask, |comp| {
        if size.is_null() {
            return Err("size pointer expected non-NULL but was NULL".into());
        }
        *size = handle::<M>(state, comp.inst.state_id, f)?
            .snap
            .to_bytes()?
            .len();
        Ok(Status::Ok)
    })
}

pub unsafe fn serialize_fmu_state_as<M: Model>(
    c: *mut c_void,
    state: *mut c_void,
    bytes: *mut u8,
    size: usize,
    f: &StateFns,
) -> Status {
    call::<M>(c, f.serialize, f.mask, |comp| {
        let b = handle::<M>(state, comp.inst.state_id, f)?.snap.to_bytes()?;
        if size < b.len() {
            return Err(format!(
                "size expected >= {} ({}) but was {size}",
                b.len(),
                f.size
            ));
        }
        let out = slice_mut(bytes, b.len(), "serializedState")?;
        out.copy_from_slice(&b);
        Ok(Status::Ok)
    })
}

pub unsafe fn deserialize_fmu_state_as<M: Model>(
    c: *mut c_void,
    bytes: *const u8,
    size: usize,
    state: *mut *mut c_void,
    f: &StateFns,
) -> Status {
    call::<M>(c, f.deserialize, f.mask, |comp| {
        if state.is_null() {
            return Err("FMUstate pointer expected non-NULL but was NULL".into());
        }
        let b = slice(bytes, size, "serializedState")?;
        ok(store(state, comp.inst.snapshot_from_bytes(b)?, f))
    })
}

pub unsafe fn get_fmu_state<M: Model>(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    get_fmu_state_as::<M>(c, state, &FMI2_STATE_FNS)
}

pub unsafe fn set_fmu_state<M: Model>(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    set_fmu_state_as::<M>(c, state, &FMI2_STATE_FNS)
}

pub unsafe fn free_fmu_state<M: Model>(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    free_fmu_state_as::<M>(c, state, &FMI2_STATE_FNS)
}

pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    serialized_fmu_state_size_as::<M>(c, state, size, &FMI2_STATE_FNS)
}

pub unsafe fn serialize_fmu_state<M: Model>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    bytes: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    serialize_fmu_state_as::<M>(c, state, bytes as *mut u8, size, &FMI2_STATE_FNS)
}

pub unsafe fn de_serialize_fmu_state<M: Model>(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    deserialize_fmu_state_as::<M>(c, bytes as *const u8, size, state, &FMI2_STATE_FNS)
}
