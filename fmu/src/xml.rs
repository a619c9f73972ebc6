//! Generates `modelDescription.xml` and `documentation/index.html` from the
//! variable table ([`crate::vars`]). The GUID is a hash of the XML written
//! with a placeholder GUID, so it changes whenever anything in it changes.

use crate::vars::{Access, Causality, Type, ENUMS, UNITS, VARS};
use std::fmt::Write;
use std::sync::OnceLock;

pub const MODEL_NAME: &str = "DualAxisINS";
pub const MODEL_IDENTIFIER: &str = "DualAxisINS";
const GUID_PLACEHOLDER: &str = "@GUID@";

/// Log categories: name, description. Index = bit in the enabled mask.
pub static LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusError",
        "Calls that return fmi2Error (always logged)",
    ),
    ("logStatusWarning", "Calls that return fmi2Warning"),
    ("logEvents", "Position fixes, resets, initialization"),
    ("logCalls", "Every FMI call (verbose)"),
];
pub const LOG_ERROR: usize = 0;
pub const LOG_WARNING: usize = 1;
pub const LOG_EVENTS: usize = 2;
pub const LOG_CALLS: usize = 3;

/// Default experiment (s).
pub const DEFAULT_START_S: f64 = 0.0;
pub const DEFAULT_STOP_S: f64 = 3600.0;
pub const DEFAULT_STEP_S: f64 = 1.0;

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Shortest round-trip representation of an f64 (Rust's `{}` for f64 is
/// round-trip exact), with an explicit exponent form for tiny/huge values.
fn num(x: f64) -> String {
    let s = format!("{x}");
    if s.len() > 18 {
        format!("{x:e}")
    } else {
        s
    }
}

/// The 1-based indices (position in ModelVariables) of the outputs.
pub fn output_indices() -> Vec<usize> {
    VARS.iter()
        .enumerate()
        .filter(|(_, v)| v.causality() == Causality::Output)
        .map(|(i, _)| i + 1)
        .collect()
}

fn model_description_with(guid: &str) -> String {
    let mut x = String::new();
    let w = &mut x;
    writeln!(w, r#"<?xml version="1.0" encoding="UTF-8"?>"#).unwrap();
    writeln!(w, "<!-- Generated from the variable table in fmu/src/vars.rs by `cargo xtask fmu` (or UPDATE_MODEL_DESCRIPTION=1 cargo test -p drins-fmu). Do not edit. -->").unwrap();
    writeln!(
        w,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{MODEL_NAME}" guid="{guid}" description="Dual-axis rotational INS simulator (Zheng et al. 2015): turntable, IMU errors, damped strapdown, TPR resets" generationTool="drins-fmu {}" variableNamingConvention="structured">"#,
        env!("CARGO_PKG_VERSION")
    )
    .unwrap();
    writeln!(
        w,
        r#"  <CoSimulation modelIdentifier="{MODEL_IDENTIFIER}" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>"#
    )
    .unwrap();
    writeln!(w, "  <UnitDefinitions>").unwrap();
    for u in UNITS {
        writeln!(w, r#"    <Unit name="{}">"#, esc(u.name)).unwrap();
        if let Some((e, factor)) = u.base {
            let mut attrs = String::new();
            for (name, exp) in ["kg", "m", "s", "A", "K", "mol", "cd", "rad"].iter().zip(e) {
                if exp != 0 {
                    write!(attrs, r#" {name}="{exp}""#).unwrap();
                }
            }
            if factor != 1.0 {
                write!(attrs, r#" factor="{}""#, num(factor)).unwrap();
            }
            writeln!(w, "      <BaseUnit{attrs}/>").unwrap();
        }
        for (d, f) in u.display {
            writeln!(
                w,
                r#"      <DisplayUnit name="{}" factor="{}"/>"#,
                esc(d),
                num(*f)
            )
            .unwrap();
        }
        writeln!(w, "    </Unit>").unwrap();
    }
    writeln!(w, "  </UnitDefinitions>").unwrap();
    writeln!(w, "  <TypeDefinitions>").unwrap();
    for t in ENUMS {
        writeln!(
            w,
            r#"    <SimpleType name="{}" description="{}">"#,
            t.name,
            esc(t.description)
        )
        .unwrap();
        writeln!(w, "      <Enumeration>").unwrap();
        for (n, v, d) in t.items {
            writeln!(
                w,
                r#"        <Item name="{n}" value="{v}" description="{}"/>"#,
                esc(d)
            )
            .unwrap();
        }
        writeln!(w, "      </Enumeration>").unwrap();
        writeln!(w, "    </SimpleType>").unwrap();
    }
    writeln!(w, "  </TypeDefinitions>").unwrap();
    writeln!(w, "  <LogCategories>").unwrap();
    for (n, d) in LOG_CATEGORIES {
        writeln!(w, r#"    <Category name="{n}" description="{}"/>"#, esc(d)).unwrap();
    }
    writeln!(w, "  </LogCategories>").unwrap();
    writeln!(
        w,
        r#"  <DefaultExperiment startTime="{}" stopTime="{}" stepSize="{}"/>"#,
        num(DEFAULT_START_S),
        num(DEFAULT_STOP_S),
        num(DEFAULT_STEP_S)
    )
    .unwrap();
    writeln!(w, "  <ModelVariables>").unwrap();
    for (i, v) in VARS.iter().enumerate() {
        let causality = match v.causality() {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        };
        writeln!(w, "    <!-- index {} -->", i + 1).unwrap();
        let initial = v
            .initial()
            .map(|s| format!(r#" initial="{s}""#))
            .unwrap_or_default();
        writeln!(
            w,
            r#"    <ScalarVariable name="{}" valueReference="{}" description="{}" causality="{causality}" variability="{}"{initial}>"#,
            esc(v.name),
            v.vr,
            esc(v.description),
            v.variability()
        )
        .unwrap();
        let mut attrs = String::new();
        if let Type::Enum(e) = v.ty {
            write!(attrs, r#" declaredType="{}""#, ENUMS[e].name).unwrap();
        }
        if let Some(u) = v.unit {
            write!(attrs, r#" unit="{}""#, esc(u)).unwrap();
        }
        if let Some(m) = v.min {
            write!(
                attrs,
                r#" min="{}""#,
                if v.ty == Type::Real {
                    num(m)
                } else {
                    format!("{}", m as i64)
                }
            )
            .unwrap();
        }
        if let Some(m) = v.max {
            write!(
                attrs,
                r#" max="{}""#,
                if v.ty == Type::Real {
                    num(m)
                } else {
                    format!("{}", m as i64)
                }
            )
            .unwrap();
        }
        if let Some(s) = v.start() {
            let s = match v.ty {
                Type::Real => num(s),
                Type::Integer | Type::Enum(_) => format!("{}", s as i64),
                Type::Boolean => (if s != 0.0 { "true" } else { "false" }).to_string(),
            };
            write!(attrs, r#" start="{s}""#).unwrap();
        }
        let elem = match v.ty {
            Type::Real => "Real",
            Type::Integer => "Integer",
            Type::Boolean => "Boolean",
            Type::Enum(_) => "Enumeration",
        };
        writeln!(w, "      <{elem}{attrs}/>").unwrap();
        writeln!(w, "    </ScalarVariable>").unwrap();
    }
    writeln!(w, "  </ModelVariables>").unwrap();
    writeln!(w, "  <ModelStructure>").unwrap();
    let outs = output_indices();
    writeln!(w, "    <Outputs>").unwrap();
    for i in &outs {
        writeln!(w, r#"      <Unknown index="{i}" dependencies=""/>"#).unwrap();
    }
    writeln!(w, "    </Outputs>").unwrap();
    // Every output is initial="calculated", so InitialUnknowns = Outputs.
    writeln!(w, "    <InitialUnknowns>").unwrap();
    for i in &outs {
        writeln!(w, r#"      <Unknown index="{i}" dependencies=""/>"#).unwrap();
    }
    writeln!(w, "    </InitialUnknowns>").unwrap();
    writeln!(w, "  </ModelStructure>").unwrap();
    writeln!(w, "</fmiModelDescription>").unwrap();
    x
}

/// FNV-1a, 64 bit, from a given offset basis (stable across Rust versions,
/// unlike `DefaultHasher`).
fn fnv1a(bytes: &[u8], basis: u64) -> u64 {
    bytes.iter().fold(basis, |h, b| {
        (h ^ *b as u64).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The GUID: a 128-bit hash of the model description written with a placeholder.
pub fn guid() -> &'static str {
    static GUID: OnceLock<String> = OnceLock::new();
    GUID.get_or_init(|| guid_of(&model_description_with(GUID_PLACEHOLDER)))
}

/// The model description written with the GUID placeholder (what [`guid`] hashes).
pub fn model_description_unhashed() -> String {
    model_description_with(GUID_PLACEHOLDER)
}

/// The GUID of a model description body: two FNV-1a-64 hashes with different
/// offset bases, printed as `{8-4-4-4-12}` hex digits.
pub fn guid_of(body: &str) -> String {
    let a = fnv1a(body.as_bytes(), 0xcbf2_9ce4_8422_2325);
    let b = fnv1a(body.as_bytes(), 0x6c62_272e_07bb_0142);
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

/// The complete modelDescription.xml.
pub fn model_description() -> String {
    model_description_with(guid())
}

/// `documentation/index.html`: the variable table as HTML.
pub fn documentation_html() -> String {
    let mut h = String::new();
    let w = &mut h;
    writeln!(
        w,
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{MODEL_NAME}</title>"
    )
    .unwrap();
    writeln!(w, "<style>body{{font-family:sans-serif}}td,th{{border:1px solid #ccc;padding:2px 6px}}table{{border-collapse:collapse}}</style></head><body>").unwrap();
    writeln!(w, "<h1>{MODEL_NAME}.fmu (FMI 2.0 Co-Simulation)</h1>").unwrap();
    writeln!(
        w,
        "<p>GUID <code>{}</code>. Generated from the variable table of drins-fmu.</p>",
        guid()
    )
    .unwrap();
    writeln!(w, "{}", table_markup(true)).unwrap();
    writeln!(w, "<h2>Enumerations</h2><ul>").unwrap();
    for t in ENUMS {
        let items: Vec<String> = t
            .items
            .iter()
            .map(|(n, v, _)| format!("{n} = {v}"))
            .collect();
        writeln!(w, "<li><b>{}</b>: {}</li>", t.name, items.join(", ")).unwrap();
    }
    writeln!(w, "</ul>\n<h2>Behaviour</h2><p>At fmi2DoStep(t, h) the FMU applies an external fix on a rising edge of fix.valid, sets the damping reference from ref.v_* while ref.valid, reports the distance between its internal truth and the truth inputs at t as truth.tracking_error, extrapolates the inputs to t + h (with the input derivatives of fmi2SetRealInputDerivatives when given, else position along the input velocity with velocity and attitude held) and runs every IMU tick up to t + h. No direct feedthrough.</p>").unwrap();
    writeln!(w, "</body></html>").unwrap();
    h
}

/// The variable table as an HTML table (`html`) or a Markdown table.
pub fn table_markup(html: bool) -> String {
    let mut s = String::new();
    let head = [
        "name",
        "vr",
        "type",
        "causality",
        "variability",
        "unit",
        "start",
        "min",
        "max",
        "description",
    ];
    if html {
        s.push_str("<table><tr>");
        for c in head {
            write!(s, "<th>{c}</th>").unwrap();
        }
        s.push_str("</tr>\n");
    } else {
        writeln!(s, "| {} |", head.join(" | ")).unwrap();
        writeln!(s, "|{}", "---|".repeat(head.len())).unwrap();
    }
    for v in VARS {
        let ty = match v.ty {
            Type::Enum(e) => ENUMS[e].name.to_string(),
            t => t.family().to_string(),
        };
        let causality = match v.access {
            Access::Param { .. } => "parameter",
            Access::Input { .. } => "input",
            Access::Output(_) => "output",
        };
        let f = |x: Option<f64>| x.map(num).unwrap_or_default();
        let cells = [
            v.name.to_string(),
            v.vr.to_string(),
            ty,
            causality.to_string(),
            v.variability().to_string(),
            v.unit.unwrap_or("").to_string(),
            f(v.start()),
            f(v.min),
            f(v.max),
            v.description.to_string(),
        ];
        if html {
            s.push_str("<tr>");
            for c in cells {
                write!(s, "<td>{}</td>", esc(&c)).unwrap();
            }
            s.push_str("</tr>\n");
        } else {
            writeln!(
                s,
                "| {} |",
                cells.map(|c| c.replace('|', "\\|")).join(" | ")
            )
            .unwrap();
        }
    }
    if html {
        s.push_str("</table>");
    }
    s
}
