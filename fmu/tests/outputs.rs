//! The FMU's outputs are the core's output table: for the same run, every
//! output of the FMU has the value of the CLI record's column of the same name.

use drins::outputs::OUTPUTS;
use drins::runner::{run, Record};
use drins::truth::source::TruthSourceConfig;
use drins::Scenario;
use drins_fmu::vars::{self, Access};
use drins_fmu::Instance;

const LAT_DEG: f64 = 30.3947;
const LON_DEG: f64 = 114.3494;
const H_M: f64 = 25.0;
const ROLL_DEG: f64 = -1.0;
const PITCH_DEG: f64 = 2.0;
const HEADING_DEG: f64 = 30.0;
const SEED: f64 = 11.0;

/// A run: length, scheduled fix times (conventional resets), record interval.
struct Run {
    duration_h: f64,
    fixes_h: &'static [f64],
    every_s: u32,
}

const ONE_FIX: Run = Run {
    duration_h: 0.5,
    fixes_h: &[0.25],
    every_s: 60,
};

fn vr(name: &str) -> u32 {
    vars::by_name(name).unwrap().vr
}

fn scenario(r: &Run) -> Scenario {
    let mut sc = Scenario::default();
    sc.run.duration_h = r.duration_h;
    sc.run.comm_step_s = 1.0;
    sc.run.output_interval_s = r.every_s as f64;
    sc.truth = TruthSourceConfig::Stationary {
        latitude_deg: LAT_DEG,
        longitude_deg: LON_DEG,
        height_m: H_M,
        roll_deg: ROLL_DEG,
        pitch_deg: PITCH_DEG,
        heading_deg: HEADING_DEG,
    };
    sc.sim.seed = SEED as u64;
    sc.sim.reset.method = drins::reset::ResetMethod::Conventional;
    sc.sim.reset.fix_times_h = r.fixes_h.to_vec();
    sc
}

/// The CLI's records of a stationary run with conventional fixes.
fn cli_records(r: &Run) -> Vec<Record> {
    let mut out = Vec::new();
    run(&scenario(r), |s| out.push(Record::from_sim(s)), |_| {}).unwrap();
    out
}

/// The same run through the FMU instance (1-s steps, attitude derivatives 0
/// as the stationary source gives), outputs read every `r.every_s`.
fn fmu_rows(r: &Run, extra: &[(&str, f64)]) -> Vec<Vec<(&'static str, f64)>> {
    let mut i = Instance::new();
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.set(vr("seed"), "Integer", SEED).unwrap();
    i.set(vr("reset.method"), "Integer", 1.0).unwrap();
    for (n, t) in ["reset.t1", "reset.t2"].iter().zip(r.fixes_h) {
        i.set(vr(n), "Real", *t).unwrap();
    }
    for (n, x) in extra {
        i.set(vr(n), "Real", *x).unwrap();
    }
    for (n, x) in [
        ("truth.latitude", LAT_DEG),
        ("truth.longitude", LON_DEG),
        ("truth.height", H_M),
        ("truth.roll", ROLL_DEG),
        ("truth.pitch", PITCH_DEG),
        ("truth.heading", HEADING_DEG),
    ] {
        i.set(vr(n), "Real", x).unwrap();
    }
    // Every read below also checks that one call for all outputs of a type
    // (one shared view: nav, errors and metrics computed once) gives what
    // reading them one by one gives, bit for bit.
    let read = |i: &Instance| {
        let outs: Vec<_> = vars::VARS
            .iter()
            // The model's outputs (not the shell's status rows, tests/status.rs).
            .filter(|v| matches!(v.access, Access::Output(_)))
            .collect();
        for family in ["Real", "Integer", "Boolean"] {
            let of: Vec<_> = outs.iter().filter(|v| v.ty.family() == family).collect();
            let vrs: Vec<u32> = of.iter().map(|v| v.vr).collect();
            let many = i.get_many(&vrs, family).unwrap();
            for (v, x) in of.iter().zip(&many) {
                let one = i.get(v.vr, family).unwrap();
                assert_eq!(
                    x.to_bits(),
                    one.to_bits(),
                    "{}: get_many {x} vs get {one}",
                    v.name
                );
            }
        }
        outs.iter()
            .map(|v| (v.name, i.get(v.vr, v.ty.family()).unwrap()))
            .collect::<Vec<_>>()
    };
    read(&i); // InitializationMode: the simulator as it would be built now
    i.exit_initialization_mode().unwrap();
    let mut rows = vec![read(&i)];
    let steps = (r.duration_h * 3600.0) as u32;
    for k in 0..steps {
        for n in ["truth.roll", "truth.pitch", "truth.heading"] {
            i.set_input_derivative(vr(n), 1, 0.0).unwrap();
        }
        i.do_step(k as f64, 1.0).unwrap();
        if (k + 1) % r.every_s == 0 {
            rows.push(read(&i));
        }
    }
    rows
}

#[test]
fn fmu_outputs_equal_the_cli_record_of_the_same_name() {
    let cli = cli_records(&ONE_FIX);
    let fmu = fmu_rows(&ONE_FIX, &[]);
    assert_eq!(cli.len(), fmu.len());
    // Every core output is an FMU output, with the output's id as value reference.
    for o in OUTPUTS {
        let v = vars::by_name(o.name).unwrap_or_else(|| panic!("{} not in the FMU", o.name));
        assert_eq!(v.vr, o.id, "{}", o.name);
        assert!(matches!(v.access, Access::Output(_)), "{}", o.name);
    }
    for (rec, row) in cli.iter().zip(&fmu) {
        for (name, x) in row {
            // The FMU measures the tracking error at the start of a step
            // against its inputs (fmu/src/vars/output_rows.rs: output_var).
            if *name == "truth.tracking_error" || name.starts_with("metrics.") {
                continue;
            }
            let y = rec.get(name).unwrap();
            assert_eq!(
                x.to_bits(),
                y.to_bits(),
                "{name} at {} h: FMU {x} vs CLI {y}",
                rec.time_h
            );
        }
    }
    let last = cli.last().unwrap();
    assert_eq!(last.get("reset.count"), Some(1.0));
    assert!(last.get("error.up").unwrap() != 0.0);
}

#[test]
fn fmu_metrics_are_the_core_metrics_observed_at_every_communication_point() {
    use drins::metrics::TprMetricsBuilder;
    use drins::units::ARCMIN;
    let r = Run {
        duration_h: 0.75,
        fixes_h: &[0.25, 0.5],
        every_s: 1,
    };
    const WINDOW_H: f64 = 0.1;
    // The core's builder fed every communication point of the CLI run.
    let mut b = TprMetricsBuilder::for_fix_times(r.fixes_h, &[WINDOW_H]).unwrap();
    let (sim, _) = run(&scenario(&r), |s| b.observe(s), |_| {}).unwrap();
    let m = b.finish(&sim);
    let rows = fmu_rows(&r, &[("metrics.window", WINDOW_H)]);
    let last = rows.last().unwrap();
    let get = |n: &str| last.iter().find(|(k, _)| *k == n).unwrap().1;
    for (name, want) in [
        ("metrics.phi_up_before_t2", m.phi_up_before_t2_rad / ARCMIN),
        ("metrics.phi_up_after_t2", m.phi_up_after_t2_rad / ARCMIN),
        ("metrics.max_radial_window", m.max_radial_m[0]),
        ("metrics.max_radial_after_t2", m.max_radial_to_end_m),
        ("metrics.rms_radial_after_t2", m.rms_radial_m),
    ] {
        assert_eq!(
            get(name).to_bits(),
            want.to_bits(),
            "{name}: {} vs {want}",
            get(name)
        );
    }
    assert!(m.max_radial_m[0] < m.max_radial_to_end_m, "{m:?}");
    // Before t2 the "after" figures are 0 (undefined).
    let early = &rows[600];
    let e = |n: &str| early.iter().find(|(k, _)| *k == n).unwrap().1;
    assert_eq!(e("metrics.phi_up_after_t2"), 0.0);
    assert!(e("metrics.phi_up_before_t2") != 0.0);
}
