//! The FMU's outputs are the core's output table: for the same run, every
//! output of the FMU has the value of the CLI record's column of the same name.

use drins::outputs::OUTPUTS;
use drins::runner::{run, Record};
use drins::truth::source::TruthSourceConfig;
use drins::Scenario;
use drins_fmu::instance::Instance;
use drins_fmu::vars::{self, Access, Causality};

const LAT_DEG: f64 = 30.3947;
const LON_DEG: f64 = 114.3494;
const H_M: f64 = 25.0;
const ROLL_DEG: f64 = -1.0;
const PITCH_DEG: f64 = 2.0;
const HEADING_DEG: f64 = 30.0;
const DURATION_H: f64 = 0.5;
const FIX_T1_H: f64 = 0.25;
const SEED: f64 = 11.0;

fn vr(name: &str) -> u32 {
    vars::by_name(name).unwrap().vr
}

/// The CLI's records of a stationary run with one conventional fix.
fn cli_records() -> Vec<Record> {
    let mut sc = Scenario::default();
    sc.run.duration_h = DURATION_H;
    sc.run.comm_step_s = 1.0;
    sc.run.output_interval_s = 60.0;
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
    sc.sim.reset.fix_times_h = vec![FIX_T1_H];
    let mut out = Vec::new();
    run(&sc, |s| out.push(Record::from_sim(s)), |_| {}).unwrap();
    out
}

/// The same run through the FMU instance (1-s steps, attitude derivatives 0
/// as the stationary source gives), outputs read every 60 s.
fn fmu_rows() -> Vec<Vec<(&'static str, f64)>> {
    let mut i = Instance::new();
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.set(vr("seed"), "Integer", SEED).unwrap();
    i.set(vr("reset.method"), "Integer", 1.0).unwrap();
    i.set(vr("reset.t1"), "Real", FIX_T1_H).unwrap();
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
    i.exit_initialization_mode().unwrap();
    let read = |i: &Instance| {
        vars::VARS
            .iter()
            .filter(|v| v.causality() == Causality::Output)
            .map(|v| (v.name, i.get(v.vr, v.ty.family()).unwrap()))
            .collect::<Vec<_>>()
    };
    let mut rows = vec![read(&i)];
    let steps = (DURATION_H * 3600.0) as u32;
    for k in 0..steps {
        for n in ["truth.roll", "truth.pitch", "truth.heading"] {
            i.set_input_derivative(vr(n), 1, 0.0).unwrap();
        }
        i.do_step(k as f64, 1.0).unwrap();
        if (k + 1) % 60 == 0 {
            rows.push(read(&i));
        }
    }
    rows
}

#[test]
fn fmu_outputs_equal_the_cli_record_of_the_same_name() {
    let cli = cli_records();
    let fmu = fmu_rows();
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
            // against its inputs (fmu/src/vars.rs: output_var).
            if *name == "truth.tracking_error" {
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
