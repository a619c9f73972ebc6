//! The parameter rows: the core parameter table's rows with an FMU
//! variable ([`drins::params`]), the scheduled-fix slots `reset.t1` …
//! `reset.t16` and the FMU's own `metrics.*` parameters, and the values
//! they set ([`Params`]).

use super::*;

/// Scheduled-fix slots `reset.t1` … `reset.t16` (FMI 2.0 has no array
/// parameters): the nonzero ones, in slot order, are the core's
/// `reset.fix_times_h`.
pub const FIX_SLOTS: usize = 16;

/// Parameters: the simulator configuration plus the scheduled fix times.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Params {
    pub cfg: SimConfig,
    /// Scheduled fixes (h), slot k = `reset.t{k+1}`; 0 = none.
    pub reset_t_h: [f64; FIX_SLOTS],
    /// Second fix time of the reset metrics (h); 0 = the second scheduled fix.
    pub metrics_t2_h: f64,
    /// Window after t₂ of `metrics.max_radial_window` (h).
    pub metrics_window_h: f64,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            cfg: SimConfig::default(),
            reset_t_h: [0.0; FIX_SLOTS],
            metrics_t2_h: 0.0,
            metrics_window_h: PAPER_WINDOW_H,
        }
    }
}

impl Params {
    /// The configuration the simulator is built from.
    pub fn sim_config(&self) -> SimConfig {
        let mut cfg = self.cfg.clone();
        cfg.reset.fix_times_h = drins::reset::ResetConfig::fix_times_from_slots(&self.reset_t_h);
        cfg
    }

    /// t₂ of the reset metrics (h; 0 = none): `metrics.t2`, else the second
    /// scheduled fix in time order.
    pub fn metrics_t2_h(&self) -> f64 {
        if self.metrics_t2_h > 0.0 {
            return self.metrics_t2_h;
        }
        let mut fixes = self.sim_config().reset.fix_times_h;
        fixes.sort_by(f64::total_cmp);
        fixes.get(1).copied().unwrap_or(0.0)
    }

    /// A message of the core in the FMU's names: each backquoted scenario key
    /// of a parameter becomes its FMU variable (`gyro.arw_deg_per_sqrt_h` →
    /// `gyro.arw`), and `reset.fix_times_h[k]` the slot `reset.tN` that holds
    /// the k-th nonzero time ([`sim_config`](Self::sim_config)).
    pub fn interface_names(&self, msg: &str) -> String {
        let slot = |key: &str| {
            let k: usize = key
                .strip_prefix("reset.fix_times_h[")?
                .strip_suffix(']')?
                .parse()
                .ok()?;
            let n = self
                .reset_t_h
                .iter()
                .enumerate()
                .filter(|(_, t)| **t != 0.0);
            n.map(|(i, _)| FIX_SLOT_VARS[i].name).nth(k)
        };
        let name = |key: &str| {
            slot(key).or_else(|| {
                SimConfig::table()
                    .iter()
                    .find(|r| r.key == key)
                    .and_then(|r| r.fmu)
                    .map(|f| f.name)
            })
        };
        // Backquoted segments are the odd pieces of a split on '`'.
        msg.split('`')
            .enumerate()
            .map(|(i, piece)| match (i % 2, name(piece)) {
                (1, Some(n)) => n,
                _ => piece,
            })
            .collect::<Vec<_>>()
            .join("`")
    }
}

/// A scheduled-fix slot parameter (`reset.t1` … `reset.t16`, [`FIX_SLOTS`]).
macro_rules! fix_slot {
    ($name:literal, $vr:literal, $i:literal, $desc:literal) => {
        pr(
            $name,
            $vr,
            "h",
            $desc,
            |p| p.reset_t_h[$i],
            |p, v| p.reset_t_h[$i] = v,
        )
    };
}

/// A Real parameter of the FMU's own, >= 0.
const fn pr(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    description: &'static str,
    get: fn(&Params) -> f64,
    set: fn(&mut Params, f64),
) -> Var {
    Var {
        name,
        vr,
        ty: Type::Real,
        unit: Some(unit),
        min: Some(0.0),
        max: None,
        description,
        access: Access::Param { get, set },
    }
}

/// The scheduled-fix slots: slot k lands on `reset.fix_times_h[k]` when the
/// slots before it are set.
static FIX_SLOT_VARS: [Var; FIX_SLOTS] = [
    fix_slot!("reset.t1", 137, 0, "First scheduled fix (0 = none)"),
    fix_slot!("reset.t2", 138, 1, "Second scheduled fix (0 = none)"),
    fix_slot!(
        "reset.t3",
        184,
        2,
        "Scheduled fix 3 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t4",
        185,
        3,
        "Scheduled fix 4 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t5",
        186,
        4,
        "Scheduled fix 5 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t6",
        187,
        5,
        "Scheduled fix 6 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t7",
        188,
        6,
        "Scheduled fix 7 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t8",
        189,
        7,
        "Scheduled fix 8 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t9",
        190,
        8,
        "Scheduled fix 9 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t10",
        191,
        9,
        "Scheduled fix 10 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t11",
        192,
        10,
        "Scheduled fix 11 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t12",
        193,
        11,
        "Scheduled fix 12 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t13",
        194,
        12,
        "Scheduled fix 13 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t14",
        195,
        13,
        "Scheduled fix 14 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t15",
        196,
        14,
        "Scheduled fix 15 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t16",
        197,
        15,
        "Scheduled fix 16 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
];

/// Parameters of the FMU itself, not of the simulator: how its `metrics.*`
/// outputs are computed (the scenario's metrics are the CLI's own columns).
static METRICS_PARAMS: [Var; 2] = [
    pr(
        "metrics.t2",
        147,
        "h",
        "Second fix time t2 of the metrics.* outputs (0 = the second scheduled fix reset.t*; set it for external fixes)",
        |p| p.metrics_t2_h,
        |p, v| p.metrics_t2_h = v,
    ),
    pr(
        "metrics.window",
        148,
        "h",
        "Window W after t2 of metrics.max_radial_window (the paper's 51 h)",
        |p| p.metrics_window_h,
        |p, v| p.metrics_window_h = v,
    ),
];

/// The simulator's configuration in the parameters: the core's rows
/// ([`SimConfig::table`]) read and write it through this.
struct Cfg;

impl Lens for Cfg {
    type Root = Params;
    type Target = SimConfig;
    fn get(p: &Params) -> &SimConfig {
        &p.cfg
    }
    fn get_mut(p: &mut Params) -> &mut SimConfig {
        &mut p.cfg
    }
}

/// The FMU variable of a core row that has one (value reference, name, unit,
/// description from its declaration; min/max from its range or its choice
/// items; start = the default, read through the getter).
fn param_var(row: &params::Param<Params>) -> Option<(Group, Var)> {
    let f = row.fmu?;
    let params::Access::Value { kind, get, set } = row.access else {
        return None;
    };
    let (ty, (min, max)) = match kind {
        params::Kind::Real => (Type::Real, row.range.fmi_bounds()),
        params::Kind::Integer => (Type::Integer, row.range.fmi_bounds()),
        params::Kind::Boolean => (Type::Boolean, (None, None)),
        params::Kind::Choice(items) => {
            let (lo, hi) = drins_fmi2_shell::table::choice_range(items);
            (Type::Choice(items), (Some(lo), Some(hi)))
        }
    };
    let var = Var {
        name: f.name,
        vr: f.vr,
        ty,
        unit: f.unit,
        min,
        max,
        description: f.description,
        access: Access::Param { get, set },
    };
    Some((f.group, var))
}

/// Every parameter with its scenario key (None: the FMU's own), in the
/// order of ModelVariables: by [`Group`], the core's rows before the FMU's
/// own in each, each in declaration order.
pub(super) fn parameters() -> Vec<(Var, Option<String>)> {
    let mut all: Vec<(Group, Var, Option<String>)> = params::rows::<Cfg>()
        .iter()
        .filter_map(|row| param_var(row).map(|(g, v)| (g, v, Some(row.key.clone()))))
        .collect();
    let slots = FIX_SLOT_VARS.iter().enumerate();
    all.extend(slots.map(|(k, v)| (Group::Reset, *v, Some(format!("reset.fix_times_h[{k}]")))));
    all.extend(METRICS_PARAMS.iter().map(|v| (Group::Metrics, *v, None)));
    all.sort_by_key(|p| p.0);
    all.into_iter().map(|(_, v, k)| (v, k)).collect()
}
