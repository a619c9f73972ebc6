//! The scenario key of every parameter, derived from the setters themselves.
//!
//! A parameter's key is the path in the scenario's `[sim]` table (the serde
//! form of [`SimConfig`](drins::SimConfig)) where the value set through the
//! FMU lands *unchanged*: each setter is probed on a parameter set, the
//! configuration the simulator would be built from ([`Params::sim_config`])
//! is compared with the unprobed one, and the single leaf that changed — and
//! now holds the probe value, so no unit conversion sits in between — is the
//! key (`gyro.bias_deg_per_h[0]`, `reset.fix_times_h[2]`). A parameter
//! without such a leaf has no key. The keys are appended to the variable
//! descriptions of modelDescription.xml (`[sim] <key>`), so a master that maps
//! scenario files onto the FMU (examples/dask_campaign) reads them from the
//! FMU it runs and no hand-kept table can drift from the binary.

use crate::vars::{Access, Params, Type, Var, FIX_SLOTS, VARS};
use serde_json::Value;

/// The probe base: the defaults with every fix slot filled (1, 2, … h), so
/// that probing slot k changes element k of `fix_times_h` and nothing else.
fn base() -> Params {
    let mut p = Params::default();
    for (i, t) in p.reset_t_h.iter_mut().enumerate() {
        *t = (i + 1) as f64;
    }
    debug_assert_eq!(p.sim_config().reset.fix_times_h.len(), FIX_SLOTS);
    p
}

fn config_json(p: &Params) -> Value {
    serde_json::to_value(p.sim_config()).expect("SimConfig serializes")
}

/// The leaves (path, new value) where `b` differs from `a`.
fn diff(a: &Value, b: &Value, path: &mut Vec<String>, out: &mut Vec<(String, Value)>) {
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            for (k, va) in x {
                let vb = y.get(k).unwrap_or(&Value::Null);
                path.push(if path.is_empty() {
                    k.clone()
                } else {
                    format!(".{k}")
                });
                diff(va, vb, path, out);
                path.pop();
            }
        }
        (Value::Array(x), Value::Array(y)) if x.len() == y.len() => {
            for (i, (va, vb)) in x.iter().zip(y).enumerate() {
                path.push(format!("[{i}]"));
                diff(va, vb, path, out);
                path.pop();
            }
        }
        _ if a != b => out.push((path.concat(), b.clone())),
        _ => {}
    }
}

/// The scenario key of a parameter (None for inputs, outputs and a parameter
/// whose value does not land unchanged on one scenario leaf).
pub fn scenario_key(v: &Var) -> Option<String> {
    let Access::Param { get, set } = v.access else {
        return None;
    };
    let b = base();
    let x = get(&b);
    let probe = match v.ty {
        Type::Boolean => (x == 0.0) as u8 as f64,
        Type::Choice(items) => items.iter().map(|i| i.1 as f64).find(|i| *i != x)?,
        Type::Integer => x + 1.0,
        Type::Real => x + 0.5,
        Type::String => return None,
    };
    let mut p = b.clone();
    set(&mut p, probe);
    let mut out = Vec::new();
    diff(
        &config_json(&b),
        &config_json(&p),
        &mut Vec::new(),
        &mut out,
    );
    let [(key, landed)] = <[_; 1]>::try_from(out).ok()?;
    let same = match (v.ty, &landed) {
        (Type::Boolean, Value::Bool(t)) => *t == (probe != 0.0),
        (Type::Choice(items), Value::String(name)) => {
            items.iter().any(|i| i.0 == name && i.1 as f64 == probe)
        }
        (Type::Integer | Type::Real, Value::Number(n)) => n.as_f64() == Some(probe),
        _ => false,
    };
    same.then_some(key)
}

/// The keys of every variable, in table order (None where there is none).
pub fn scenario_keys() -> &'static [Option<String>] {
    static KEYS: std::sync::OnceLock<Vec<Option<String>>> = std::sync::OnceLock::new();
    KEYS.get_or_init(|| VARS.iter().map(scenario_key).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vars::{by_name, Causality};

    fn key(name: &str) -> Option<String> {
        scenario_key(by_name(name).unwrap())
    }

    /// Parameters of the FMU itself, not of the simulator: how its
    /// `metrics.*` outputs are computed (the scenario's metrics are the
    /// CLI's own columns).
    const FMU_ONLY: [&str; 2] = ["metrics.t2", "metrics.window"];

    #[test]
    fn every_parameter_has_one_key_and_no_two_share_it() {
        let mut seen = std::collections::HashSet::new();
        for (v, k) in VARS.iter().zip(scenario_keys()) {
            if FMU_ONLY.contains(&v.name) {
                assert!(k.is_none(), "{} is FMU-only but has the key {k:?}", v.name);
            } else if v.causality() == Causality::Parameter {
                let k = k
                    .as_ref()
                    .unwrap_or_else(|| panic!("{} has no scenario key", v.name));
                assert!(seen.insert(k.clone()), "{} shares the key {k}", v.name);
            } else {
                assert!(k.is_none(), "{}", v.name);
            }
        }
    }

    #[test]
    fn known_keys() {
        for (name, k) in [
            ("imu.rate", "imu_rate_hz"),
            ("seed", "seed"),
            ("gyro.bias_sigma", "gyro.bias_sigma_deg_per_h"),
            ("gyro.bias_y", "gyro.bias_deg_per_h[1]"),
            ("accel.bias_z", "accel.bias_ug[2]"),
            ("turntable.scheme", "turntable.scheme"),
            ("damping.enabled", "damping.enabled"),
            ("damping.log_noise", "damping.log.noise_mps"),
            ("reset.method", "reset.method"),
            ("reset.t1", "reset.fix_times_h[0]"),
            ("reset.t2", "reset.fix_times_h[1]"),
            ("reset.t16", "reset.fix_times_h[15]"),
            ("fix.noise", "reset.fix_noise_m"),
        ] {
            assert_eq!(key(name).as_deref(), Some(k), "{name}");
        }
        assert_eq!(key("truth.latitude"), None);
        assert_eq!(key("error.radial"), None);
    }
}
