//! `cargo xtask ssp`: SSP 1.0 packages of the Trajectory → DualAxisINS system
//! (`target/ssp/WuhanKaifeng.ssp`, `target/ssp/Ship.ssp`) and the same systems
//! as OSP configurations (`target/ssp/<Name>/OspSystemStructure.xml`).
//!
//! Parameter values are `ssv:Real`/`ssv:Integer`/`ssv:Boolean` only (libcosim
//! and ecos reject `ssv:Enumeration`). The INS truth start values are the
//! trajectory's outputs at t = 0, computed here by the Trajectory model
//! itself, so a master that initializes before connecting starts right.
//! The routes, their `trajectory.kind` values and durations come from the
//! core's registry of named trajectories (`drins::truth::routes`).

use drins::truth::routes;
use drins::truth::source::RouteGenerator;
use drins_trajectory_fmu::{vars as tv, Trajectory};
use std::fmt::Write as _;

/// A parameter value.
#[derive(Clone, Copy, Debug)]
pub enum Val {
    Real(f64),
    Int(i64),
    Bool(bool),
}

/// One packaged system.
pub struct System {
    pub name: &'static str,
    pub description: &'static str,
    pub stop_s: f64,
    pub step_s: f64,
    pub traj: Vec<(&'static str, Val)>,
    pub ins: Vec<(&'static str, Val)>,
    /// Connected signals (same name on both sides): Real truth.*, and the fix signals where used.
    pub real_links: Vec<&'static str>,
    pub bool_links: Vec<&'static str>,
}

pub const TRUTH: [&str; 9] = [
    "truth.latitude",
    "truth.longitude",
    "truth.height",
    "truth.v_east",
    "truth.v_north",
    "truth.v_up",
    "truth.roll",
    "truth.pitch",
    "truth.heading",
];

/// The name of every component's parameter set: ecos applies the sets of
/// one name across components (`init(parameter_set = "initialValues")`).
pub const PARAMETER_SET: &str = "initialValues";

/// INS outputs declared as connectors so that SSP masters that record
/// connectors (fmpy's `simulate_ssp`) report them.
pub const OBSERVED: [(&str, &str); 6] = [
    ("error.radial", "<ssc:Real/>"),
    ("error.phi_up", "<ssc:Real/>"),
    ("tpr.azimuth_estimate", "<ssc:Real/>"),
    ("truth.tracking_error", "<ssc:Real/>"),
    ("reset.count", "<ssc:Integer/>"),
    ("ins.latitude", "<ssc:Real/>"),
];

/// Table 1 after calibration with the main job's rotation and damping (`CALIBRATED` in examples/cosim/report.py).
fn main_job_sensors() -> Vec<(&'static str, Val)> {
    vec![
        ("gyro.scale_factor_sigma", Val::Real(0.0)),
        ("gyro.misalignment_sigma", Val::Real(0.0)),
        ("accel.scale_factor_sigma", Val::Real(0.0)),
        ("accel.misalignment_sigma", Val::Real(0.0)),
        ("turntable.scheme", Val::Int(2)),
        ("damping.enabled", Val::Bool(true)),
        ("damping.ratio", Val::Real(0.707)),
        ("seed", Val::Int(1)),
    ]
}

/// The trajectory's outputs at t = 0 for these parameters, from the Trajectory model.
pub fn truth_at_start(traj: &[(&'static str, Val)]) -> Result<Vec<(&'static str, f64)>, String> {
    let mut m = Trajectory::default();
    m.setup_experiment(0.0, None)?;
    m.enter_initialization_mode()?;
    for (n, v) in traj {
        let var = tv::by_name(n).ok_or_else(|| format!("Trajectory has no variable {n}"))?;
        let (fam, x) = match v {
            Val::Real(x) => ("Real", *x),
            Val::Int(i) => ("Integer", *i as f64),
            Val::Bool(b) => ("Boolean", if *b { 1.0 } else { 0.0 }),
        };
        m.set(var.vr, fam, x)?;
    }
    TRUTH
        .iter()
        .map(|n| Ok((*n, m.get(tv::by_name(n).expect("truth output").vr, "Real")?)))
        .collect()
}

/// Trajectory's parameters that select a named route of the registry over its default duration.
fn route_params(route: &RouteGenerator) -> Vec<(&'static str, Val)> {
    let kind = routes::kind_of(route).expect("the systems' routes are in the registry");
    vec![
        ("trajectory.kind", Val::Int(kind.value.into())),
        ("trajectory.duration", Val::Real(route.default_duration_h)),
        ("trajectory.seed", Val::Int(1)),
    ]
}

pub fn wuhan_kaifeng() -> System {
    let mut ins = main_job_sensors();
    ins.extend([
        ("reset.method", Val::Int(2)),
        ("reset.t1", Val::Real(72.0)),
        ("reset.t2", Val::Real(76.0)),
        ("fix.noise", Val::Real(3.0)),
    ]);
    System {
        name: "WuhanKaifeng",
        description: "Wuhan-Kaifeng field test (Zheng et al. 2015, section 5): Trajectory (route wuhan_kaifeng, 133 h) drives DualAxisINS; Table 1 sensors after calibration, 16-position rotation, damping 0.707, TPR with scheduled fixes at 72 h and 76 h",
        stop_s: routes::WUHAN_KAIFENG.default_duration_h * 3600.0,
        step_s: 1.0,
        traj: route_params(&routes::WUHAN_KAIFENG),
        ins,
        real_links: TRUTH.to_vec(),
        bool_links: vec![],
    }
}

pub fn ship() -> System {
    let mut ins = main_job_sensors();
    ins.extend([
        ("reset.method", Val::Int(2)),
        ("reset.t1", Val::Real(0.0)),
        ("reset.t2", Val::Real(0.0)),
        // The ship's log: truth velocity x (1 + 0.5 %) + a current of (0.05, 0.03) m/s.
        ("damping.log_scale_factor", Val::Real(5000.0)),
        ("damping.log_bias_east", Val::Real(0.05)),
        ("damping.log_bias_north", Val::Real(0.03)),
    ]);
    let mut real_links = TRUTH.to_vec();
    real_links.extend(["fix.latitude", "fix.longitude"]);
    let mut traj = route_params(&routes::SHIP);
    traj.extend([
        ("gnss.t1", Val::Real(36.0)),
        ("gnss.t2", Val::Real(40.0)),
        ("gnss.noise", Val::Real(3.0)),
    ]);
    System {
        name: "Ship",
        description: "Ship at sea for 72 h: Trajectory (route ship) drives DualAxisINS and gives it GNSS fixes at 36 h and 40 h (fix.* connected, 3 m noise); log-referenced damping (0.5 % scale, current 0.05/0.03 m/s), TPR",
        stop_s: routes::SHIP.default_duration_h * 3600.0,
        // The ship's waves need <= 0.5 s without input derivatives
        // (docs/cosimulation.md: step sizes).
        step_s: 0.5,
        traj,
        ins,
        real_links,
        bool_links: vec!["fix.valid"],
    }
}

fn num(x: f64) -> String {
    drins_fmi2_shell::xml::num(x)
}

fn ssv(v: &Val) -> String {
    match v {
        Val::Real(x) => format!(r#"<ssv:Real value="{}"/>"#, num(*x)),
        Val::Int(i) => format!(r#"<ssv:Integer value="{i}"/>"#),
        Val::Bool(b) => format!(r#"<ssv:Boolean value="{b}"/>"#),
    }
}

fn ssc(v: &Val) -> &'static str {
    match v {
        Val::Real(_) => "<ssc:Real/>",
        Val::Int(_) => "<ssc:Integer/>",
        Val::Bool(_) => "<ssc:Boolean/>",
    }
}

/// INS parameters plus the truth start values.
pub fn ins_values(sys: &System) -> Result<Vec<(&'static str, Val)>, String> {
    let mut v = sys.ins.clone();
    for (n, x) in truth_at_start(&sys.traj)? {
        v.push((n, Val::Real(x)));
    }
    Ok(v)
}

fn component(
    w: &mut String,
    name: &str,
    source: &str,
    outputs: &[(&str, &'static str)],
    inputs: &[(&str, &'static str)],
    params: &[(&'static str, Val)],
) {
    writeln!(
        w,
        r#"      <ssd:Component name="{name}" type="application/x-fmu-sharedlibrary" source="{source}">"#
    )
    .unwrap();
    writeln!(w, "        <ssd:Connectors>").unwrap();
    for (kind, list) in [("output", outputs), ("input", inputs)] {
        for (n, t) in list {
            writeln!(
                w,
                r#"          <ssd:Connector name="{n}" kind="{kind}">{t}</ssd:Connector>"#
            )
            .unwrap();
        }
    }
    for (n, v) in params {
        // Truth start values bind the INS inputs; everything else is a parameter.
        let kind = if TRUTH.contains(n) {
            "input"
        } else {
            "parameter"
        };
        if kind == "input" && inputs.iter().any(|(i, _)| i == n) {
            continue;
        }
        writeln!(
            w,
            r#"          <ssd:Connector name="{n}" kind="{kind}">{}</ssd:Connector>"#,
            ssc(v)
        )
        .unwrap();
    }
    writeln!(w, "        </ssd:Connectors>").unwrap();
    writeln!(w, "        <ssd:ParameterBindings>").unwrap();
    writeln!(w, "          <ssd:ParameterBinding>").unwrap();
    writeln!(w, "            <ssd:ParameterValues>").unwrap();
    writeln!(
        w,
        r#"              <ssv:ParameterSet version="1.0" name="{PARAMETER_SET}">"#
    )
    .unwrap();
    writeln!(w, "                <ssv:Parameters>").unwrap();
    for (n, v) in params {
        writeln!(
            w,
            r#"                  <ssv:Parameter name="{n}">{}</ssv:Parameter>"#,
            ssv(v)
        )
        .unwrap();
    }
    writeln!(w, "                </ssv:Parameters>").unwrap();
    writeln!(w, "              </ssv:ParameterSet>").unwrap();
    writeln!(w, "            </ssd:ParameterValues>").unwrap();
    writeln!(w, "          </ssd:ParameterBinding>").unwrap();
    writeln!(w, "        </ssd:ParameterBindings>").unwrap();
    writeln!(w, "      </ssd:Component>").unwrap();
}

/// SystemStructure.ssd of a system whose FMUs sit in `resources/`.
pub fn ssd(sys: &System) -> Result<String, String> {
    let ins = ins_values(sys)?;
    let links: Vec<(&str, &'static str)> = sys
        .real_links
        .iter()
        .map(|n| (*n, "<ssc:Real/>"))
        .chain(sys.bool_links.iter().map(|n| (*n, "<ssc:Boolean/>")))
        .collect();
    let mut w = ssd_head(sys.name, sys.description);
    component(
        &mut w,
        "trajectory",
        "resources/Trajectory.fmu",
        &links,
        &[],
        &sys.traj,
    );
    // The INS outputs a master should record, as (unconnected) output connectors.
    component(
        &mut w,
        "ins",
        "resources/DualAxisINS.fmu",
        &OBSERVED,
        &links,
        &ins,
    );
    writeln!(w, "    </ssd:Elements>").unwrap();
    writeln!(w, "    <ssd:Connections>").unwrap();
    for (n, _) in &links {
        writeln!(
            w,
            r#"      <ssd:Connection startElement="trajectory" startConnector="{n}" endElement="ins" endConnector="{n}"/>"#
        )
        .unwrap();
    }
    ssd_tail(&mut w, sys.stop_s);
    Ok(w)
}

/// The XML declaration and the line saying who wrote the file.
fn generated_xml() -> String {
    let mut w = String::new();
    writeln!(w, r#"<?xml version="1.0" encoding="UTF-8"?>"#).unwrap();
    writeln!(
        w,
        "<!-- Generated by `cargo xtask ssp` (xtask/src/ssp.rs). -->"
    )
    .unwrap();
    w
}

/// The SSD up to the opening of `<ssd:Elements>`.
fn ssd_head(name: &str, description: &str) -> String {
    let mut w = generated_xml();
    writeln!(
        w,
        r#"<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="{name}" generationTool="drins xtask">"#
    )
    .unwrap();
    writeln!(
        w,
        r#"  <ssd:System name="{name}" description="{description}">"#
    )
    .unwrap();
    writeln!(w, "    <ssd:Elements>").unwrap();
    w
}

/// The SSD from the closing of `<ssd:Connections>` to the end.
fn ssd_tail(w: &mut String, stop_s: f64) {
    writeln!(w, "    </ssd:Connections>").unwrap();
    writeln!(w, "  </ssd:System>").unwrap();
    writeln!(
        w,
        r#"  <ssd:DefaultExperiment startTime="0" stopTime="{}"/>"#,
        num(stop_s)
    )
    .unwrap();
    writeln!(w, "</ssd:SystemStructureDescription>").unwrap();
}

/// OspSystemStructure.xml for libcosim, FMUs given relative to the file.
pub fn osp(sys: &System, traj_src: &str, ins_src: &str) -> Result<String, String> {
    let ins = ins_values(sys)?;
    let links: Vec<_> = sys
        .real_links
        .iter()
        .chain(sys.bool_links.iter())
        .map(|n| ("trajectory", *n, "ins", *n))
        .collect();
    Ok(osp_xml(
        sys.step_s,
        &[("trajectory", traj_src, &sys.traj), ("ins", ins_src, &ins)],
        &links,
    ))
}

/// A simulator of an OSP file: name, FMU source relative to the file, initial values.
type OspSimulator<'a> = (&'a str, &'a str, &'a [(&'static str, Val)]);

/// An OspSystemStructure.xml: the simulators and the connections
/// (start simulator, variable, end simulator, variable).
fn osp_xml(step_s: f64, sims: &[OspSimulator], links: &[(&str, &str, &str, &str)]) -> String {
    let mut w = generated_xml();
    writeln!(
        w,
        r#"<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">"#
    )
    .unwrap();
    writeln!(w, "  <StartTime>0.0</StartTime>").unwrap();
    writeln!(w, "  <BaseStepSize>{}</BaseStepSize>", num(step_s)).unwrap();
    writeln!(w, "  <Algorithm>fixedStep</Algorithm>").unwrap();
    writeln!(w, "  <Simulators>").unwrap();
    for (name, src, params) in sims {
        writeln!(w, r#"    <Simulator name="{name}" source="{src}">"#).unwrap();
        writeln!(w, "      <InitialValues>").unwrap();
        for (n, v) in params.iter() {
            let val = match v {
                Val::Real(x) => format!(r#"<Real value="{}"/>"#, num(*x)),
                Val::Int(i) => format!(r#"<Integer value="{i}"/>"#),
                Val::Bool(b) => format!(r#"<Boolean value="{b}"/>"#),
            };
            writeln!(
                w,
                r#"        <InitialValue variable="{n}">{val}</InitialValue>"#
            )
            .unwrap();
        }
        writeln!(w, "      </InitialValues>").unwrap();
        writeln!(w, "    </Simulator>").unwrap();
    }
    writeln!(w, "  </Simulators>").unwrap();
    writeln!(w, "  <Connections>").unwrap();
    for (a, va, b, vb) in links {
        writeln!(
            w,
            r#"    <VariableConnection><Variable simulator="{a}" name="{va}"/><Variable simulator="{b}" name="{vb}"/></VariableConnection>"#
        )
        .unwrap();
    }
    writeln!(w, "  </Connections>").unwrap();
    writeln!(w, "</OspSystemStructure>").unwrap();
    w
}

/// The examples/dp_vessel system, navigation in the loop: DPVessel.fmu (the
/// pythonfmu model of examples/dp_vessel/vessel.py) gives north, east, yaw in
/// flat NED straight to the INS's local.x, local.y, local.yaw (truth.frame =
/// local_ned, derived velocity, origin in the North Sea), and its DP
/// controller is fed the INS's nav.x, nav.y, nav.yaw. The INS parameters are
/// those of `INS_PARAMS` in examples/dp_vessel/dp.py.
pub mod dp_vessel {
    use super::*;

    pub const NAME: &str = "DPVessel";
    pub const DESCRIPTION: &str = "DP vessel (examples/dp_vessel, pythonfmu) with DualAxisINS in the loop: vessel north/east/yaw (flat NED, 25 Hz) to local.x/local.y/local.yaw (truth.frame local_ned, derived velocity, origin 61N 2E), nav.x/nav.y/nav.yaw back to the DP controller; 1 h";
    pub const STOP_S: f64 = 3600.0;
    pub const STEP_S: f64 = 0.04;
    /// (vessel output, INS input)
    pub const TRUTH_LINKS: [(&str, &str); 3] = [
        ("north", "local.x"),
        ("east", "local.y"),
        ("yaw", "local.yaw"),
    ];
    /// (INS output, vessel input)
    pub const NAV_LINKS: [(&str, &str); 3] = [
        ("nav.x", "measured.north"),
        ("nav.y", "measured.east"),
        ("nav.yaw", "measured.yaw"),
    ];
    /// INS outputs a master should record, beyond the connected ones.
    pub const OBSERVED: [&str; 3] = ["error.north", "error.east", "error.radial"];

    pub fn ins() -> Vec<(&'static str, Val)> {
        vec![
            ("truth.frame", Val::Int(1)),
            ("truth.derive_velocity", Val::Bool(true)),
            ("seed", Val::Int(1)),
            ("origin.latitude", Val::Real(61.0)),
            ("origin.longitude", Val::Real(2.0)),
            ("origin.height", Val::Real(0.0)),
            ("gyro.scale_factor_sigma", Val::Real(0.0)),
            ("gyro.misalignment_sigma", Val::Real(0.0)),
            ("accel.scale_factor_sigma", Val::Real(0.0)),
            ("accel.misalignment_sigma", Val::Real(0.0)),
        ]
    }

    fn links() -> Vec<(&'static str, &'static str, &'static str, &'static str)> {
        TRUTH_LINKS
            .iter()
            .map(|(o, i)| ("vessel", *o, "ins", *i))
            .chain(NAV_LINKS.iter().map(|(o, i)| ("ins", *o, "vessel", *i)))
            .collect()
    }

    /// SystemStructure.ssd with the FMUs in `resources/`.
    pub fn ssd() -> String {
        const REAL: &str = "<ssc:Real/>";
        let mut w = ssd_head(NAME, DESCRIPTION);
        let vessel_out: Vec<_> = TRUTH_LINKS.iter().map(|(o, _)| (*o, REAL)).collect();
        let vessel_in: Vec<_> = NAV_LINKS.iter().map(|(_, i)| (*i, REAL)).collect();
        component(
            &mut w,
            "vessel",
            "resources/DPVessel.fmu",
            &vessel_out,
            &vessel_in,
            &[],
        );
        let ins_out: Vec<_> = NAV_LINKS
            .iter()
            .map(|(o, _)| *o)
            .chain(OBSERVED)
            .map(|o| (o, REAL))
            .collect();
        let ins_in: Vec<_> = TRUTH_LINKS.iter().map(|(_, i)| (*i, REAL)).collect();
        component(
            &mut w,
            "ins",
            "resources/DualAxisINS.fmu",
            &ins_out,
            &ins_in,
            &ins(),
        );
        writeln!(w, "    </ssd:Elements>").unwrap();
        writeln!(w, "    <ssd:Connections>").unwrap();
        for (a, va, b, vb) in links() {
            writeln!(
                w,
                r#"      <ssd:Connection startElement="{a}" startConnector="{va}" endElement="{b}" endConnector="{vb}"/>"#
            )
            .unwrap();
        }
        ssd_tail(&mut w, STOP_S);
        w
    }

    /// The same system as an OspSystemStructure.xml.
    pub fn osp(vessel_src: &str, ins_src: &str) -> String {
        osp_xml(
            STEP_S,
            &[("vessel", vessel_src, &[]), ("ins", ins_src, &ins())],
            &links(),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn systems_select_their_route_by_the_registry_value() {
        for (sys, route) in [
            (wuhan_kaifeng(), routes::WUHAN_KAIFENG),
            (ship(), routes::SHIP),
        ] {
            let kind = sys
                .traj
                .iter()
                .find(|(n, _)| *n == "trajectory.kind")
                .map(|(_, v)| *v);
            assert!(
                matches!(kind, Some(Val::Int(k)) if routes::by_value(k as i32).map(|k| k.name()) == Some(route.name)),
                "{}: {kind:?}",
                sys.name
            );
            assert_eq!(sys.stop_s, route.default_duration_h * 3600.0);
            // Trajectory.fmu sets up this route from these parameters.
            assert!(truth_at_start(&sys.traj).is_ok(), "{}", sys.name);
        }
    }

    #[test]
    fn dp_vessel_connects_the_vessel_to_the_ins_with_no_adapter() {
        let ssd = dp_vessel::ssd();
        assert_eq!(ssd.matches("<ssd:Component ").count(), 2);
        assert_eq!(ssd.matches("<ssd:Connection ").count(), 6);
        for c in [
            r#"startElement="vessel" startConnector="north" endElement="ins" endConnector="local.x""#,
            r#"startElement="ins" startConnector="nav.yaw" endElement="vessel" endConnector="measured.yaw""#,
        ] {
            assert!(ssd.contains(c), "{c}");
        }
        // truth.frame and truth.derive_velocity are parameters, not truth inputs
        assert!(ssd.contains(r#"<ssd:Connector name="truth.frame" kind="parameter">"#));
        assert!(ssd.contains(r#"<ssd:Connector name="truth.derive_velocity" kind="parameter">"#));
        let osp = dp_vessel::osp("v.fmu", "i.fmu");
        assert!(osp.contains("<BaseStepSize>0.04</BaseStepSize>"), "{osp}");
    }
}
