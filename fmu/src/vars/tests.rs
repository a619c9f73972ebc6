use super::*;

#[test]
fn the_table_is_consistent() {
    identity().check().unwrap();
}

#[test]
fn nine_geodetic_and_nine_local_continuous_inputs() {
    // fmpy 0.3.32 allocates exactly 9 input derivatives: a master that
    // feeds one frame's nine inputs with derivatives fits that buffer.
    let n = VARS
        .iter()
        .filter(|v| v.variability() == "continuous" && v.causality() == Causality::Input)
        .count();
    assert_eq!(n, N_TRUTH);
}

#[test]
fn setters_round_trip_through_getters() {
    let mut p = Params::default();
    let mut i = Inputs::default();
    for v in VARS.iter() {
        let x = match v.ty {
            Type::Real => 0.25,
            Type::Boolean => 1.0,
            Type::Integer => 7.0,
            Type::Choice(items) => items[1].1 as f64,
            Type::String => continue, // status.message, an output
        };
        match v.access {
            Access::Param { get, set } => {
                set(&mut p, x);
                assert_eq!(get(&p), x, "{}", v.name);
            }
            Access::Input { get, set, .. } => {
                set(&mut i, x);
                assert_eq!(get(&i), x, "{}", v.name);
            }
            Access::Output(_) | Access::Text { .. } | Access::Health(_) => {}
        }
    }
}

#[test]
fn check_value_names_variable_and_value() {
    let scheme = by_name("turntable.scheme").unwrap();
    let e = scheme.check_value(7.0).unwrap_err();
    assert!(e.contains("turntable.scheme") && e.contains('7'), "{e}");
    let lat = by_name("truth.latitude").unwrap();
    let e = lat.check_value(91.0).unwrap_err();
    assert!(e.contains("truth.latitude") && e.contains("91"), "{e}");
    assert!(lat.check_value(f64::NAN).unwrap_err().contains("NaN"));
}

#[test]
fn choice_items_are_the_core_specs() {
    let items = |name| by_name(name).unwrap().ty.choices().unwrap();
    let scheme: Vec<_> = items("turntable.scheme").iter().map(|i| i.0).collect();
    assert_eq!(scheme, ["none", "single_axis_4", "dual_axis_16"]);
    for (name, v, d) in items("turntable.scheme") {
        let s = drins::turntable::Scheme::ALL[*v as usize].spec();
        assert_eq!((s.name, s.description), (*name, *d));
    }
    let methods = items("reset.method");
    assert_eq!(methods.len(), drins::reset::ResetMethod::ALL.len());
    for (name, v, d) in methods {
        let s = drins::reset::ResetMethod::ALL[*v as usize].spec();
        assert_eq!((s.name, s.description), (*name, *d));
    }
}

#[test]
fn fix_times_zero_means_none() {
    let mut p = Params::default();
    assert!(p.sim_config().reset.fix_times_h.is_empty());
    p.reset_t_h[0] = 2.0;
    assert_eq!(p.sim_config().reset.fix_times_h, vec![2.0]);
    p.reset_t_h[5] = 9.0;
    p.reset_t_h[FIX_SLOTS - 1] = 30.0;
    assert_eq!(p.sim_config().reset.fix_times_h, vec![2.0, 9.0, 30.0]);
}
