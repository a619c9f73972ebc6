//! What a model supplies to the shell: its identity and variable table
//! ([`Identity`]), how it is built at fmi2ExitInitializationMode
//! ([`Model::init`]), one communication step ([`Model::step`]), the view its
//! outputs are read from ([`Model::view`], [`Model::output`]) and its
//! evolving state for FMU states ([`Model::save`], [`Model::restore`]).
//! Everything else — the FMI state machine, times, the variable dispatch, the
//! FMU-state bytes, logging and the C entry points — is the shell's.

use crate::table::{choice_list, choice_range, Access, Health, Table, Type, Var};
use crate::xml::Unit;
use crate::R;
use serde::de::DeserializeOwned;
use serde::Serialize;
use std::path::Path;
use std::sync::OnceLock;

/// A model of the shell (the physics, or the truth generator, of one FMU).
/// All methods are safe Rust.
pub trait Model: Clone + Sized + 'static {
    /// The fixed parameters (written by the table's setters before
    /// initialization; the defaults are the start values).
    type Params: Clone + Default + Serialize + DeserializeOwned;
    /// The inputs (`()` for a model without any).
    type Inputs: Clone + Default + Serialize + DeserializeOwned;
    /// How an output row reads its value from a [`Model::View`].
    type Getter: Copy + Send + Sync + 'static;
    /// What one fmi2Get* call reads its outputs from (built once per call,
    /// so outputs that share work compute it once).
    type View<'a>
    where
        Self: 'a;
    /// The evolving part of the model, as an FMU state holds it: what
    /// [`restore`](Model::restore) cannot rebuild from the parameters.
    type Saved: Serialize + DeserializeOwned;
    /// The layout version of [`Saved`](Model::Saved) (part of the FMU-state header).
    const STATE_VERSION: u32;

    fn identity() -> &'static Identity<Self>;

    /// fmi2ExitInitializationMode: the model built from the parameters and
    /// the inputs at the start time. Also used to compute the outputs in
    /// InitializationMode (its events are then dropped).
    fn init(ctx: &Ctx<Self>, events: &mut Events) -> R<Self>;

    /// fmi2DoStep(t, h), after the shell checked t and h. `derivatives[k]`
    /// is the first derivative of the k-th continuous input of the table
    /// (fmi2SetRealInputDerivatives) for this step, if given. An event of
    /// category [`crate::LOG_WARNING`] makes the call return fmi2Warning.
    fn step(
        &mut self,
        ctx: &Ctx<Self>,
        derivatives: &[Option<f64>],
        t_s: f64,
        h_s: f64,
        events: &mut Events,
    ) -> R;

    fn view(&self) -> Self::View<'_>;

    /// The value of an output row.
    fn output(view: &Self::View<'_>, get: Self::Getter) -> f64;

    fn save(&self) -> Self::Saved;

    /// The model of a decoded FMU state: rebuilt from the parameters (and
    /// inputs) like [`init`](Model::init), with the evolving part validated
    /// against them; `time_s` is the state's communication point.
    fn restore(ctx: &Ctx<Self>, time_s: f64, saved: Self::Saved) -> R<Self>;
}

/// What the model sees of the instance: the configuration and the
/// experiment's start.
pub struct Ctx<'a, M: Model> {
    pub params: &'a M::Params,
    pub inputs: &'a M::Inputs,
    pub start_time_s: f64,
    /// The experiment's stop time (fmi2SetupExperiment), if defined.
    pub stop_time_s: Option<f64>,
    /// The FMU's resources directory (from fmi2Instantiate), if any.
    pub resource_dir: Option<&'a Path>,
}

/// Messages for the log, drained by the shell after each call: (category
/// index into the model's log categories, text).
#[derive(Debug, Default, Clone)]
pub struct Events(pub Vec<(usize, String)>);

impl Events {
    pub fn push(&mut self, category: usize, message: String) {
        self.0.push((category, message));
    }
}

/// Everything the generators and the shell need to know about a model.
pub struct Identity<M: Model> {
    pub model_name: &'static str,
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub generation_tool: &'static str,
    /// Where the table lives, for the "generated from" comments.
    pub source: &'static str,
    pub can_interpolate_inputs: bool,
    pub units: &'static [Unit],
    /// Log categories (name, description); the first four are
    /// [`crate::xml::LOG_CATEGORIES`].
    pub log_categories: &'static [(&'static str, &'static str)],
    /// (start, stop, step) in s.
    pub default_experiment: (f64, f64, f64),
    /// Model-specific HTML of the documentation's "Behaviour" section.
    pub behaviour_html: &'static str,
    /// The variable table, in the order of ModelVariables.
    pub vars: Table<M>,
    /// Text appended to the description of the row at a position (e.g. a
    /// parameter's scenario key), if any.
    pub annotate: fn(usize) -> Option<String>,
    /// The GUID and the FMI 3.0 instantiationToken, computed once from the
    /// descriptions ([`Identity::guid`], [`Identity::instantiation_token`]).
    pub guid: GuidCell,
}

/// Where an [`Identity`] keeps its GUID and its FMI 3.0 instantiationToken
/// (`GuidCell::default()`), each computed once. Inline bytes, not a
/// `String`: a static's heap memory is never freed when a host unloads the
/// binary (dlclose, FreeLibrary), so every load would keep it.
#[derive(Default)]
pub struct GuidCell(pub(crate) OnceLock<GuidText>, pub(crate) OnceLock<GuidText>);

/// A GUID as `{8-4-4-4-12}` hex digits ([`crate::xml::guid_of`]), inline.
#[derive(Debug, Clone, Copy)]
pub struct GuidText([u8; 38]);

impl GuidText {
    /// The text of a GUID written by [`crate::xml::guid_of`].
    pub(crate) fn new(guid: &str) -> Self {
        GuidText(
            guid.as_bytes()
                .try_into()
                .expect("guid_of writes 38 ASCII characters"),
        )
    }

    pub fn as_str(&self) -> &str {
        std::str::from_utf8(&self.0).expect("guid_of writes ASCII")
    }
}

/// A model's table built at run time (from tables of the core that are
/// themselves built at run time) and kept in static memory, not on the
/// heap: a static's heap memory is never freed when a host unloads the
/// binary, so a table kept in a `Vec` grew the process by its size at every
/// dlopen/dlclose cycle. `N` is the room: building more rows is a panic
/// naming both numbers (a test of the model catches it).
pub struct StaticRows<M: Model, const N: usize> {
    rows: OnceLock<([Var<M>; N], usize)>,
    build: fn() -> Vec<Var<M>>,
}

impl<M: Model, const N: usize> StaticRows<M, N> {
    /// Rows that `build` makes on first use (its `Vec` is dropped then).
    pub const fn new(build: fn() -> Vec<Var<M>>) -> Self {
        StaticRows {
            rows: OnceLock::new(),
            build,
        }
    }

    pub fn as_slice(&self) -> &[Var<M>] {
        let (rows, n) = self.rows.get_or_init(|| {
            let built = (self.build)();
            assert!(
                !built.is_empty() && built.len() <= N,
                "{} rows expected 1 to {N} (the room of the table)",
                built.len()
            );
            let mut rows = [built[0]; N];
            rows[..built.len()].copy_from_slice(&built);
            (rows, built.len())
        });
        &rows[..*n]
    }
}

impl<M: Model, const N: usize> std::ops::Deref for StaticRows<M, N> {
    type Target = [Var<M>];
    fn deref(&self) -> &[Var<M>] {
        self.as_slice()
    }
}

impl<M: Model> Identity<M> {
    /// The row's description as written: the table's text, the annotation,
    /// then the value list of a choice.
    pub fn description_of(&self, index: usize, v: &Var<M>) -> String {
        let text = match (self.annotate)(index) {
            Some(a) => format!("{} {a}", v.description),
            None => v.description.to_string(),
        };
        match v.ty.choices() {
            Some(items) => format!("{text}: {}", choice_list(items)),
            None => text,
        }
    }

    /// Checks the table against itself (every model's tests call it):
    /// unique names and value references, declared units, String rows ⇔
    /// String accessors, continuous inputs of type Real, choices whose
    /// declared range is their value list's, start values that pass their
    /// own checks.
    pub fn check(&self) -> R {
        let rows = self.vars.0;
        for (i, v) in rows.iter().enumerate() {
            let bad = |what: &str| Err(format!("{} (vr {}): {what}", v.name, v.vr));
            if rows[..i].iter().any(|w| w.name == v.name || w.vr == v.vr) {
                return bad("name or value reference used twice");
            }
            if let Some(u) = v.unit.filter(|u| !self.units.iter().any(|d| d.name == *u)) {
                return bad(&format!("unit {u} is not declared"));
            }
            let text = matches!(
                v.access,
                Access::Text { .. } | Access::Health(Health::Message)
            );
            if text != (v.ty == Type::String) {
                return bad("a String row needs a String accessor and only it");
            }
            if matches!(v.access, Access::Health(Health::Status)) && v.ty != Type::Integer {
                return bad("status must be an Integer");
            }
            if v.is_continuous_input() && v.ty != Type::Real {
                return bad("a continuous input must be Real");
            }
            if let Some(items) = v.ty.choices() {
                let (lo, hi) = choice_range(items);
                if (v.min, v.max) != (Some(lo), Some(hi)) {
                    return bad(&format!(
                        "min/max expected {lo}/{hi}, the value list's range"
                    ));
                }
            }
            if let Some(x) = v.start() {
                v.check_value(x)?;
            }
        }
        Ok(())
    }

    /// Number of continuous inputs (the derivative slots).
    pub fn n_continuous_inputs(&self) -> usize {
        self.vars.continuous_inputs().count()
    }
}
