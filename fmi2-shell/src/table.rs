//! The generic variable table: one row per FMI variable (name, value
//! reference, type, unit, range, description) with typed accessors into the
//! model's parameters, inputs and outputs. The same rows drive the get/set
//! dispatch of [`crate::Instance`] and the XML, HTML and Markdown writers of
//! [`crate::xml`]; the causality, variability, initial attribute and start
//! value of a row follow from its accessor, and start values are read through
//! the getters from the defaults, so the description cannot disagree with
//! the binary.
//!
//! Values cross the table as `f64` (Integers and Booleans are exact in an
//! f64); the conversion to the FMI C types is in [`crate::fns`].

use crate::lifecycle::FmiVersion;
use crate::{Model, R};

/// The values of an Integer choice: (name, value, description).
pub type Choices = &'static [(&'static str, i32, &'static str)];

/// FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Type {
    Real,
    Integer,
    Boolean,
    String,
    /// An Integer with a closed list of values (FMI Integer, not
    /// Enumeration: libcosim and ecos drop Enumeration variables).
    Choice(Choices),
}

impl Type {
    /// The FMI type name, which is also the accessor family
    /// (fmi2GetReal / fmi2GetInteger / …) that reads and writes it.
    pub fn family(self) -> &'static str {
        match self {
            Type::Real => "Real",
            Type::Integer | Type::Choice(_) => "Integer",
            Type::Boolean => "Boolean",
            Type::String => "String",
        }
    }

    /// The type's name in a version: FMI 3.0 writes Real as Float64 and
    /// Integer (and choices) as Int32; Boolean and String keep their names.
    pub fn name_in(self, v: FmiVersion) -> &'static str {
        match (v, self) {
            (FmiVersion::Fmi3, Type::Real) => "Float64",
            (FmiVersion::Fmi3, Type::Integer | Type::Choice(_)) => "Int32",
            _ => self.family(),
        }
    }

    pub fn choices(self) -> Option<Choices> {
        match self {
            Type::Choice(items) => Some(items),
            _ => None,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

impl Causality {
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

/// Where a row's value lives.
pub enum Access<M: Model> {
    /// A fixed numeric parameter: settable in Instantiated and
    /// InitializationMode only.
    Param {
        get: fn(&M::Params) -> f64,
        set: fn(&mut M::Params, f64),
    },
    /// A fixed String parameter.
    Text {
        get: fn(&M::Params) -> &str,
        set: fn(&mut M::Params, &str),
    },
    /// An input, settable until termination; `discrete` = piecewise
    /// constant, otherwise continuous (it takes input derivatives).
    Input {
        get: fn(&M::Inputs) -> f64,
        set: fn(&mut M::Inputs, f64),
        discrete: bool,
    },
    /// A calculated output, read from the model's view ([`Model::output`]).
    Output(M::Getter),
    /// An output the shell keeps for every model: the instance's health
    /// ([`health_rows`]), readable in every state a get is allowed in.
    Health(Health),
}

/// What the rows of [`health_rows`] read: the shell's record of the calls
/// that failed or warned ([`crate::Instance::health`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Health {
    /// `status`: 0 ok, 1 a call returned a warning since instantiation or
    /// reset, 2 the instance is in Error (a call failed).
    Status,
    /// `status.message`: the error that put the instance in Error, else the
    /// last warning, else empty.
    Message,
}

/// The two rows of the instance's health, the same in every model: `status`
/// (Integer) and `status.message` (String) at value references `status_vr`
/// and `message_vr`. Engines that ignore the statuses of the calls (ecos
/// does) and engines that log only at a debug level show them like any
/// output.
pub const fn health_rows<M: Model>(status_vr: u32, message_vr: u32) -> [Var<M>; 2] {
    [
        Var {
            name: "status",
            vr: status_vr,
            ty: Type::Integer,
            unit: None,
            min: Some(0.0),
            max: Some(2.0),
            description: "Health of the instance, readable in every state (Error included): 0 ok, 1 a call returned a warning since instantiation or reset (the last one in status.message), 2 a call failed and the instance is in Error (why in status.message)",
            access: Access::Health(Health::Status),
        },
        Var {
            name: "status.message",
            vr: message_vr,
            ty: Type::String,
            unit: None,
            min: None,
            max: None,
            description: "The message of the call that put the instance in Error (status 2), else of the last warning (status 1), else empty",
            access: Access::Health(Health::Message),
        },
    ]
}

impl<M: Model> Clone for Access<M> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<M: Model> Copy for Access<M> {}

/// One row of the table.
pub struct Var<M: Model> {
    pub name: &'static str,
    pub vr: u32,
    pub ty: Type,
    /// Unit name (declared in the model's units).
    pub unit: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: &'static str,
    pub access: Access<M>,
}

impl<M: Model> Clone for Var<M> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<M: Model> Copy for Var<M> {}

impl<M: Model> Var<M> {
    pub fn causality(&self) -> Causality {
        match self.access {
            Access::Param { .. } | Access::Text { .. } => Causality::Parameter,
            Access::Input { .. } => Causality::Input,
            Access::Output(_) | Access::Health(_) => Causality::Output,
        }
    }

    /// FMI variability attribute.
    pub fn variability(&self) -> &'static str {
        match self.access {
            Access::Param { .. } | Access::Text { .. } => "fixed",
            Access::Input {
                discrete: false, ..
            } => "continuous",
            Access::Input { discrete: true, .. } => "discrete",
            Access::Output(_) if self.ty == Type::Real => "continuous",
            Access::Output(_) | Access::Health(_) => "discrete",
        }
    }

    /// Whether the row is a continuous input (one that takes derivatives).
    pub fn is_continuous_input(&self) -> bool {
        matches!(
            self.access,
            Access::Input {
                discrete: false,
                ..
            }
        )
    }

    /// FMI initial attribute (None = not written).
    pub fn initial(&self) -> Option<&'static str> {
        match self.causality() {
            Causality::Parameter => Some("exact"),
            Causality::Input => None,
            Causality::Output => Some("calculated"),
        }
    }

    /// Start value of a numeric parameter or input, read through its getter
    /// from the defaults.
    pub fn start(&self) -> Option<f64> {
        match self.access {
            Access::Param { get, .. } => Some(get(&M::Params::default())),
            Access::Input { get, .. } => Some(get(&M::Inputs::default())),
            Access::Text { .. } | Access::Output(_) | Access::Health(_) => None,
        }
    }

    /// Start value of a String parameter, from the defaults.
    pub fn start_text(&self) -> Option<String> {
        match self.access {
            Access::Text { get, .. } => Some(get(&M::Params::default()).to_string()),
            _ => None,
        }
    }

    /// Checks a value against the row's choice items and min/max; the
    /// message names the variable, its value reference and the value.
    pub fn check_value(&self, value: f64) -> R {
        check_value(
            self.name,
            self.vr,
            self.ty.choices(),
            self.min,
            self.max,
            value,
        )
    }
}

/// "none = 0, conventional = 1, …".
pub fn choice_list(items: Choices) -> String {
    items
        .iter()
        .map(|(n, v, _)| format!("{n} = {v}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Min and max of a choice list (the Integer's declared range).
pub fn choice_range(items: Choices) -> (f64, f64) {
    let lo = items.iter().map(|c| c.1).min().unwrap_or(0);
    let hi = items.iter().map(|c| c.1).max().unwrap_or(0);
    (lo as f64, hi as f64)
}

/// The value check of one row: finite, one of `choices` if it has them,
/// inside the declared [`min`, `max`].
pub fn check_value(
    name: &str,
    vr: u32,
    choices: Option<Choices>,
    min: Option<f64>,
    max: Option<f64>,
    value: f64,
) -> R {
    if !value.is_finite() {
        return Err(format!("{name} (vr {vr}) must be finite but was {value}"));
    }
    if let Some(items) = choices {
        if !items.iter().any(|(_, v, _)| *v as f64 == value) {
            return Err(format!(
                "{name} (vr {vr}) expected one of {} but was {value}",
                choice_list(items)
            ));
        }
    }
    if let Some(min) = min.filter(|m| value < *m) {
        return Err(format!(
            "{name} (vr {vr}) expected >= {min} but was {value}"
        ));
    }
    if let Some(max) = max.filter(|m| value > *m) {
        return Err(format!(
            "{name} (vr {vr}) expected <= {max} but was {value}"
        ));
    }
    Ok(())
}

/// Lookups in a model's table (a linear scan: the tables have ~20-130 rows).
pub struct Table<M: Model>(pub &'static [Var<M>]);

impl<M: Model> Table<M> {
    pub fn by_vr(&self, vr: u32) -> Option<&'static Var<M>> {
        self.0.iter().find(|v| v.vr == vr)
    }

    pub fn by_name(&self, name: &str) -> Option<&'static Var<M>> {
        self.0.iter().find(|v| v.name == name)
    }

    /// The row of `vr`, accessed as `family` (an FMI 2.0 type name): an
    /// unknown value reference or one of another type is an error naming both.
    pub fn get(&self, vr: u32, family: &str) -> R<&'static Var<M>> {
        self.get_in(vr, family, FmiVersion::Fmi2)
    }

    /// [`get`](Self::get) with the type names of version `v` (FMI 3.0:
    /// Float64, Int32, Boolean, String; any other name is refused by type).
    pub fn get_in(&self, vr: u32, family: &str, v: FmiVersion) -> R<&'static Var<M>> {
        let row = self
            .by_vr(vr)
            .ok_or_else(|| format!("unknown value reference {vr}"))?;
        let ty = row.ty.name_in(v);
        if ty != family {
            return Err(format!(
                "value reference {vr} ({}) is of type {ty} but was accessed as {family}",
                row.name
            ));
        }
        Ok(row)
    }

    /// The continuous inputs in table order: derivative slot k is row k of this.
    pub fn continuous_inputs(&self) -> impl Iterator<Item = &'static Var<M>> {
        self.0.iter().filter(|v| v.is_continuous_input())
    }

    /// Checks every numeric parameter and input of a parameter set and an
    /// input set (a decoded FMU state) as fmi2Set* would have.
    pub fn check_values(&self, params: &M::Params, inputs: &M::Inputs) -> R {
        for v in self.0 {
            let x = match v.access {
                Access::Param { get, .. } => get(params),
                Access::Input { get, .. } => get(inputs),
                Access::Text { .. } | Access::Output(_) | Access::Health(_) => continue,
            };
            v.check_value(x)?;
        }
        Ok(())
    }
}
