//! FMU states (fmi2GetFMUstate … fmi2DeSerializeFMUstate and fmi3GetFMUState
//! … fmi3DeserializeFMUState): one validated path for every model and both
//! versions.
//!
//! A state is the shell's part (FMI state and times, FMI 3.0 clock
//! statuses, pending input derivatives), the model's parameters and inputs,
//! and the model's evolving part ([`Model::Saved`]). In memory ([`Snapshot`])
//! it holds a copy of the model itself, so fmi2SetFMUstate is a copy. As
//! bytes it is
//!
//! `DRINSFMU` | u32 layout version | u32 model state version | id | bincode 1.3 body
//!
//! where the id is the GUID for an FMI 2.0 instance and the
//! instantiationToken for an FMI 3.0 one (so a state crosses neither models
//! nor versions: their states differ), with the body (lifecycle, parameters,
//! inputs, derivatives, saved part),
//! at most [`MAX_STATE_BYTES`] in all: a larger state is refused when it is
//! taken (fmi2GetFMUstate), not only when it is read back. Reading checks the
//! header, the size, rejects trailing bytes, and validates like a new
//! configuration: the clock ([`Lifecycle::check`]), every parameter and
//! input against its row, the derivatives, the state against the presence of
//! a model, and finally [`Model::restore`], which rebuilds the model from the
//! parameters and validates the evolving part against them.

use crate::instance::{ctx, Instance};
use crate::lifecycle::{FmiState, FmiVersion, Lifecycle};
use crate::model::Model;
use crate::R;
use drins::limits::MAX_STATE_BYTES;

/// The magic of every FMU state the shell writes.
pub const MAGIC: &[u8; 8] = b"DRINSFMU";
/// The layout of the bytes around the model's part (5: the lifecycle holds
/// the FMI 3.0 clock statuses; 4: the generic shell's layout; DualAxisINS
/// states up to 3 held the whole instance).
pub const LAYOUT_VERSION: u32 = 5;

/// An FMU state in memory: made only by [`Instance::save`] or
/// [`Instance::snapshot_from_bytes`], so every one holds a valid state.
#[derive(Clone)]
pub struct Snapshot<M: Model> {
    /// The GUID or instantiationToken of the instance that took it.
    id: &'static str,
    life: Lifecycle,
    params: M::Params,
    inputs: M::Inputs,
    derivatives: Vec<Option<f64>>,
    model: Option<M>,
}

impl<M: Model> std::fmt::Debug for Snapshot<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Snapshot")
            .field("life", &self.life)
            .field("derivatives", &self.derivatives)
            .field(
                "model",
                &self.model.as_ref().map(|_| M::identity().model_name),
            )
            .finish_non_exhaustive()
    }
}

/// [`Body`] as written, borrowing the snapshot.
type BodyRef<'a, M> = (
    &'a Lifecycle,
    &'a <M as Model>::Params,
    &'a <M as Model>::Inputs,
    &'a [Option<f64>],
    Option<<M as Model>::Saved>,
);

/// What the bytes hold after the header, in this order.
type Body<M> = (
    Lifecycle,
    <M as Model>::Params,
    <M as Model>::Inputs,
    Vec<Option<f64>>,
    Option<<M as Model>::Saved>,
);

fn header_len(id: &str) -> usize {
    16 + id.len()
}

fn too_large(n: u64) -> R {
    if n > MAX_STATE_BYTES {
        return Err(format!(
            "FMU state of {n} bytes expected at most {MAX_STATE_BYTES} bytes (drins::limits::MAX_STATE_BYTES)"
        ));
    }
    Ok(())
}

impl<M: Model> Snapshot<M> {
    pub fn lifecycle(&self) -> &Lifecycle {
        &self.life
    }

    pub fn model(&self) -> Option<&M> {
        self.model.as_ref()
    }

    fn body(&self) -> BodyRef<'_, M> {
        (
            &self.life,
            &self.params,
            &self.inputs,
            &self.derivatives,
            self.model.as_ref().map(M::save),
        )
    }

    /// The GUID or instantiationToken of the instance that took it.
    pub(crate) fn id(&self) -> &'static str {
        self.id
    }

    /// The serialized size (header included).
    fn encoded_len(&self) -> u64 {
        encoded_len(self.id, &self.body())
    }

    /// The state as bytes (fmi2SerializeFMUstate, fmi3SerializeFMUState).
    pub fn to_bytes(&self) -> R<Vec<u8>> {
        let body = self.body();
        let n = encoded_len(self.id, &body);
        too_large(n)?;
        let mut out = Vec::with_capacity(n as usize);
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&LAYOUT_VERSION.to_le_bytes());
        out.extend_from_slice(&M::STATE_VERSION.to_le_bytes());
        out.extend_from_slice(self.id.as_bytes());
        bincode::serialize_into(&mut out, &body).expect("bincode into a Vec cannot fail");
        Ok(out)
    }
}

fn encoded_len(id: &str, body: &impl serde::Serialize) -> u64 {
    let n = bincode::serialized_size(body).expect("bincode sizes plain data");
    header_len(id) as u64 + n
}

impl<M: Model> Instance<M> {
    /// fmi2GetFMUstate: a copy of the instance, refused if its bytes would
    /// exceed [`MAX_STATE_BYTES`].
    pub fn save(&self) -> R<Snapshot<M>> {
        let s = Snapshot {
            id: self.state_id,
            life: self.life.clone(),
            params: self.params.clone(),
            inputs: self.inputs.clone(),
            derivatives: self.derivatives.clone(),
            model: self.model.clone(),
        };
        too_large(s.encoded_len())?;
        Ok(s)
    }

    /// fmi2SetFMUstate / fmi3SetFMUState (of a snapshot of this instance's
    /// version: the handles and bytes are checked for it).
    pub fn restore(&mut self, s: &Snapshot<M>) {
        self.life = s.life.clone();
        self.params = s.params.clone();
        self.inputs = s.inputs.clone();
        self.derivatives = s.derivatives.clone();
        self.model = s.model.clone();
        self.events.0.clear();
    }

    /// The instance's state as bytes.
    pub fn state_bytes(&self) -> R<Vec<u8>> {
        self.save()?.to_bytes()
    }

    /// fmi2DeSerializeFMUstate: decodes and validates bytes of
    /// [`Snapshot::to_bytes`]; a model that reads files finds them in this
    /// instance's resource directory.
    pub fn snapshot_from_bytes(&self, bytes: &[u8]) -> R<Snapshot<M>> {
        let id = M::identity();
        too_large(bytes.len() as u64)?;
        let head = header_len(self.state_id);
        if bytes.len() < head || &bytes[..8] != MAGIC {
            return Err(format!(
                "FMU state expected to start with \"DRINSFMU\" but it does not ({} bytes)",
                bytes.len()
            ));
        }
        let word = |i: usize| u32::from_le_bytes(bytes[i..i + 4].try_into().expect("4 bytes"));
        if word(8) != LAYOUT_VERSION {
            return Err(format!(
                "FMU state layout version expected {LAYOUT_VERSION} but was {}",
                word(8)
            ));
        }
        if word(12) != M::STATE_VERSION {
            return Err(format!(
                "FMU state version of {} expected {} but was {}",
                id.model_name,
                M::STATE_VERSION,
                word(12)
            ));
        }
        if &bytes[16..head] != self.state_id.as_bytes() {
            return Err(match self.version {
                FmiVersion::Fmi2 => "FMU state was written by an FMU with a different GUID (or by the FMI 3.0 front)",
                FmiVersion::Fmi3 => "FMU state was written by an FMU with a different instantiationToken (or by the FMI 2.0 front)",
            }
            .into());
        }
        let body: Body<M> = drins::sim::decode_state(&bytes[head..]).map_err(|e| match e {
            drins::Error::State { reason } => format!("FMU state cannot be decoded: {reason}"),
            e => format!("FMU state cannot be decoded: {e}"),
        })?;
        self.validated(body)
            .map_err(|e| format!("FMU state is inconsistent: {e}"))
    }

    fn validated(&self, (life, params, inputs, derivatives, saved): Body<M>) -> R<Snapshot<M>> {
        let id = M::identity();
        life.check(self.version, self.life.clocks.len())?;
        if life.state == FmiState::EventMode && !self.event_mode_used {
            return Err(format!(
                "state {} expected eventModeUsed = true at instantiation",
                life.state.name()
            ));
        }
        id.vars.check_values(&params, &inputs)?;
        if derivatives.len() != id.n_continuous_inputs() {
            return Err(format!(
                "{} input derivatives expected {} (one per continuous input)",
                derivatives.len(),
                id.n_continuous_inputs()
            ));
        }
        if let Some(d) = derivatives.iter().flatten().find(|d| !d.is_finite()) {
            return Err(format!("input derivative {d} expected finite"));
        }
        let model = match (life.state.has_model(), saved) {
            (Some(false), Some(_)) => {
                return Err(format!(
                    "state {} expected no model but there is one",
                    life.state.name()
                ))
            }
            (Some(true), None) => {
                return Err(format!(
                    "state {} expected a model but there is none",
                    life.state.name()
                ))
            }
            (_, None) => None,
            (_, Some(s)) => {
                let c = ctx::<M>(&params, &inputs, &life, &self.resource_dir);
                Some(M::restore(&c, life.time_s, s)?)
            }
        };
        Ok(Snapshot {
            id: self.state_id,
            life,
            params,
            inputs,
            derivatives,
            model,
        })
    }

    /// Decodes, validates and restores state bytes.
    pub fn restore_bytes(&mut self, bytes: &[u8]) -> R {
        let s = self.snapshot_from_bytes(bytes)?;
        self.restore(&s);
        Ok(())
    }
}
