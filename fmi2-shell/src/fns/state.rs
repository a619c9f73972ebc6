//! The six FMU-state functions. An fmi2FMUstate points to a [`Handle`]: a
//! tag, the model's GUID and a [`Snapshot`]; a pointer whose tag or GUID is
//! not ours is refused before its contents are trusted.

use super::{call, ok, slice, slice_mut};
use crate::fmu_state::Snapshot;
use crate::lifecycle::mask;
use crate::model::Model;
use crate::types::*;

/// What an fmi2FMUstate points to. `repr(C)`: the tag is at offset 0 for
/// every model, so a foreign pointer is recognised by reading the tag alone.
#[repr(C)]
struct Handle<M: Model> {
    tag: u64,
    guid: &'static str,
    snap: Snapshot<M>,
}
const TAG: u64 = 0x4452_494e_5353_5441; // "DRINSSTA"

unsafe fn handle<'a, M: Model>(s: Fmi2FmuState) -> Result<&'a mut Handle<M>, String> {
    if s.is_null() {
        return Err("FMUstate expected a state from fmi2GetFMUstate but was NULL".into());
    }
    // The tag is the first field of every Handle: read it before trusting the type.
    if *(s as *const u64) != TAG {
        return Err("FMUstate expected a state of this FMU but was a foreign pointer".into());
    }
    let h = &mut *(s as *mut Handle<M>);
    if h.guid != M::identity().guid() {
        return Err("FMUstate expected a state of this FMU but was one of another model".into());
    }
    Ok(h)
}

/// Stores `snap` in `*state`: a new handle if it is NULL, else the handle it points to.
unsafe fn store<M: Model>(state: *mut Fmi2FmuState, snap: Snapshot<M>) -> Result<(), String> {
    if (*state).is_null() {
        *state = Box::into_raw(Box::new(Handle {
            tag: TAG,
            guid: M::identity().guid(),
            snap,
        })) as Fmi2FmuState;
    } else {
        handle::<M>(*state)?.snap = snap;
    }
    Ok(())
}

pub unsafe fn get_fmu_state<M: Model>(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    call::<M>(c, "fmi2GetFMUstate", mask::STATE, |comp| {
        if state.is_null() {
            return Err("FMUstate pointer expected non-NULL but was NULL".into());
        }
        ok(store(state, comp.inst.save()?))
    })
}

pub unsafe fn set_fmu_state<M: Model>(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    call::<M>(c, "fmi2SetFMUstate", mask::STATE, |comp| {
        let h = handle::<M>(state)?;
        comp.inst.restore(&h.snap);
        Ok(Fmi2Status::Ok)
    })
}

pub unsafe fn free_fmu_state<M: Model>(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    call::<M>(c, "fmi2FreeFMUstate", mask::STATE, |_| {
        if state.is_null() || (*state).is_null() {
            return Ok(Fmi2Status::Ok);
        }
        handle::<M>(*state)?;
        drop(Box::from_raw(*state as *mut Handle<M>));
        *state = std::ptr::null_mut();
        Ok(Fmi2Status::Ok)
    })
}

pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    call::<M>(c, "fmi2SerializedFMUstateSize", mask::STATE, |_| {
        if size.is_null() {
            return Err("size pointer expected non-NULL but was NULL".into());
        }
        *size = handle::<M>(state)?.snap.to_bytes()?.len();
        Ok(Fmi2Status::Ok)
    })
}

pub unsafe fn serialize_fmu_state<M: Model>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    bytes: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    call::<M>(c, "fmi2SerializeFMUstate", mask::STATE, |_| {
        let b = handle::<M>(state)?.snap.to_bytes()?;
        if size < b.len() {
            return Err(format!(
                "size expected >= {} (fmi2SerializedFMUstateSize) but was {size}",
                b.len()
            ));
        }
        let out = slice_mut(bytes as *mut u8, b.len(), "serializedState")?;
        out.copy_from_slice(&b);
        Ok(Fmi2Status::Ok)
    })
}

pub unsafe fn de_serialize_fmu_state<M: Model>(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    call::<M>(c, "fmi2DeSerializeFMUstate", mask::STATE, |comp| {
        if state.is_null() {
            return Err("FMUstate pointer expected non-NULL but was NULL".into());
        }
        let b = slice(bytes as *const u8, size, "serializedState")?;
        ok(store(state, comp.inst.snapshot_from_bytes(b)?))
    })
}
