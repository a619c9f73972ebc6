//! The scenario key of every parameter (`… [sim] <key>` in its description,
//! what examples/dask_campaign maps scenario files by) is where the value set
//! through the FMU lands unchanged: set a probe through the parameter's
//! setter, compare the configuration the simulator is built from
//! (`Params::sim_config`) before and after, and the one leaf that changed is
//! the key and holds the probe.

use drins_fmu::vars::{self, Access, Causality, Params, Type, FIX_SLOTS, VARS};
use serde_json::Value;

/// The defaults with every fix slot filled (1, 2, … h), so that setting slot
/// k changes element k of `fix_times_h` and nothing else.
fn base() -> Params {
    let mut p = Params::default();
    for (i, t) in p.reset_t_h.iter_mut().enumerate() {
        *t = (i + 1) as f64;
    }
    assert_eq!(p.sim_config().reset.fix_times_h.len(), FIX_SLOTS);
    p
}

fn config_json(p: &Params) -> Value {
    serde_json::to_value(p.sim_config()).unwrap()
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

/// Parameters of the FMU itself, not of the simulator.
const FMU_ONLY: [&str; 2] = ["metrics.t2", "metrics.window"];

#[test]
fn every_parameter_lands_unchanged_on_its_own_key() {
    let mut seen = std::collections::HashSet::new();
    let mut checked = 0;
    for (i, v) in VARS.iter().enumerate() {
        let key = vars::scenario_key(i);
        let Access::Param { get, set } = v.access else {
            assert_eq!(key, None, "{} is no parameter but has a key", v.name);
            continue;
        };
        if FMU_ONLY.contains(&v.name) {
            assert_eq!(key, None, "{} is the FMU's own", v.name);
            continue;
        }
        let key = key.unwrap_or_else(|| panic!("{} has no scenario key", v.name));
        assert!(seen.insert(key.clone()), "{} shares the key {key}", v.name);
        let b = base();
        let x = get(&b);
        let probe = match v.ty {
            Type::Boolean => f64::from(x == 0.0),
            Type::Choice(items) => items
                .iter()
                .map(|i| f64::from(i.1))
                .find(|i| *i != x)
                .unwrap(),
            Type::Integer => x + 1.0,
            Type::Real => x + 0.5,
            Type::String => unreachable!("DualAxisINS has no String parameter"),
        };
        v.check_value(probe).unwrap();
        let mut p = b.clone();
        set(&mut p, probe);
        let mut out = Vec::new();
        diff(
            &config_json(&b),
            &config_json(&p),
            &mut Vec::new(),
            &mut out,
        );
        let [(path, landed)] = <[_; 1]>::try_from(out.clone())
            .unwrap_or_else(|_| panic!("{} changed {out:?}", v.name));
        assert_eq!(path, key, "{}", v.name);
        let unchanged = match (v.ty, &landed) {
            (Type::Boolean, Value::Bool(t)) => *t == (probe != 0.0),
            (Type::Choice(items), Value::String(name)) => {
                items.iter().any(|i| i.0 == name && f64::from(i.1) == probe)
            }
            (Type::Integer | Type::Real, Value::Number(n)) => n.as_f64() == Some(probe),
            _ => false,
        };
        assert!(unchanged, "{}: {probe} landed as {landed} at {key}", v.name);
        checked += 1;
    }
    let params = VARS
        .iter()
        .filter(|v| v.causality() == Causality::Parameter);
    assert_eq!(checked, params.count() - FMU_ONLY.len());
}

#[test]
fn known_keys() {
    let key = |name: &str| {
        let i = VARS.iter().position(|v| v.name == name).unwrap();
        vars::scenario_key(i)
    };
    for (name, k) in [
        ("imu.rate", "imu_rate_hz"),
        ("seed", "seed"),
        ("gyro.bias_sigma", "gyro.bias_sigma_deg_per_h"),
        ("gyro.bias_y", "gyro.bias_deg_per_h[1]"),
        ("gyro.misalignment_yz", "gyro.misalignment_arcsec.yz"),
        (
            "gyro.g_sensitivity_xy",
            "gyro.g_sensitivity_deg_per_h_per_g[0][1]",
        ),
        ("accel.bias_z", "accel.bias_ug[2]"),
        ("turntable.scheme", "turntable.scheme"),
        ("damping.enabled", "damping.enabled"),
        ("damping.log_noise", "damping.log.noise_mps"),
        ("reset.method", "reset.method"),
        ("reset.t1", "reset.fix_times_h[0]"),
        ("reset.t2", "reset.fix_times_h[1]"),
        ("reset.t16", "reset.fix_times_h[15]"),
        ("fix.noise", "reset.fix_noise_m"),
        ("plausibility.jump_max", "plausibility.jump_max_m"),
    ] {
        assert_eq!(key(name).as_deref(), Some(k), "{name}");
    }
    assert_eq!(key("truth.latitude"), None);
    assert_eq!(key("error.radial"), None);
    assert_eq!(key("metrics.t2"), None);
}
