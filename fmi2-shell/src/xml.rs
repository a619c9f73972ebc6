//! Generates `modelDescription.xml`, the GUID and `documentation/index.html`
//! from a model's variable table, described as a [`ModelInfo`]. The GUID is a
//! hash of the XML written with a placeholder GUID, so it changes whenever
//! anything in it changes.

use std::fmt::Write;

const GUID_PLACEHOLDER: &str = "@GUID@";

/// Log categories every model declares first (indices [`crate::LOG_ERROR`] …).
pub static LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusError",
        "Calls that return fmi2Error (always logged)",
    ),
    ("logStatusWarning", "Calls that return fmi2Warning"),
    ("logEvents", "Position fixes, resets, initialization"),
    ("logCalls", "Every FMI call (verbose)"),
];

/// A unit: name, SI base-unit exponents (kg m s A K mol cd rad), factor,
/// display units (name, factor: display = factor * value).
pub struct Unit {
    pub name: &'static str,
    /// None: no BaseUnit (root-PSD units have non-integer exponents).
    pub base: Option<([i32; 8], f64)>,
    pub display: &'static [(&'static str, f64)],
}

/// FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BaseType {
    Real,
    Integer,
    Boolean,
    String,
}

impl BaseType {
    pub fn name(self) -> &'static str {
        match self {
            BaseType::Real => "Real",
            BaseType::Integer => "Integer",
            BaseType::Boolean => "Boolean",
            BaseType::String => "String",
        }
    }
}

/// The values of an Integer choice parameter: (name, value, description).
pub type Choices = &'static [(&'static str, i32, &'static str)];

/// A start value.
#[derive(Debug, Clone, PartialEq)]
pub enum Start {
    Num(f64),
    Text(String),
}

/// One variable as the XML and the documentation see it.
#[derive(Debug, Clone)]
pub struct VarInfo {
    pub name: &'static str,
    pub vr: u32,
    pub ty: BaseType,
    /// "parameter" | "input" | "output".
    pub causality: &'static str,
    pub variability: &'static str,
    pub initial: Option<&'static str>,
    pub unit: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub start: Option<Start>,
    pub description: &'static str,
    /// For Integer choice parameters: the value list (min/max are its range).
    pub choices: Option<Choices>,
}

impl VarInfo {
    /// The description with the value list of a choice appended.
    pub fn full_description(&self) -> String {
        match self.choices {
            Some(items) => format!("{}: {}", self.description, choice_list(items)),
            None => self.description.to_string(),
        }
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

/// The value check of one table row: finite, one of `choices` if it has
/// them, inside the declared [`min`, `max`]; the error names the variable,
/// its value reference and the value.
pub fn check_value(
    name: &str,
    vr: u32,
    choices: Option<Choices>,
    min: Option<f64>,
    max: Option<f64>,
    value: f64,
) -> Result<(), String> {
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

/// Everything the generators need to know about one model.
pub struct ModelInfo {
    pub model_name: &'static str,
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub generation_tool: String,
    /// Where the table lives, for the "generated from" comment.
    pub source: &'static str,
    pub can_interpolate_inputs: bool,
    pub units: &'static [Unit],
    pub log_categories: &'static [(&'static str, &'static str)],
    /// (start, stop, step) in s.
    pub default_experiment: (f64, f64, f64),
    pub vars: Vec<VarInfo>,
    /// Model-specific HTML appended to the documentation (a "Behaviour" section).
    pub behaviour_html: &'static str,
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Shortest round-trip representation of an f64 (Rust's `{}` for f64 is
/// round-trip exact), with an explicit exponent form for tiny/huge values.
pub fn num(x: f64) -> String {
    let s = format!("{x}");
    if s.len() > 18 {
        format!("{x:e}")
    } else {
        s
    }
}

impl ModelInfo {
    /// The 1-based indices (position in ModelVariables) of the outputs.
    pub fn output_indices(&self) -> Vec<usize> {
        self.vars
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == "output")
            .map(|(i, _)| i + 1)
            .collect()
    }

    fn model_description_with(&self, guid: &str) -> String {
        let mut x = String::new();
        let w = &mut x;
        writeln!(w, r#"<?xml version="1.0" encoding="UTF-8"?>"#).unwrap();
        writeln!(
            w,
            "<!-- Generated from the variable table in {} by `cargo xtask fmu`. Do not edit. -->",
            self.source
        )
        .unwrap();
        writeln!(
            w,
            r#"<fmiModelDescription fmiVersion="2.0" modelName="{}" guid="{guid}" description="{}" generationTool="{}" variableNamingConvention="structured">"#,
            self.model_name,
            esc(self.description),
            esc(&self.generation_tool)
        )
        .unwrap();
        writeln!(
            w,
            r#"  <CoSimulation modelIdentifier="{}" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="{}" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>"#,
            self.model_identifier, self.can_interpolate_inputs
        )
        .unwrap();
        writeln!(w, "  <UnitDefinitions>").unwrap();
        for u in self.units {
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
        writeln!(w, "  <LogCategories>").unwrap();
        for (n, d) in self.log_categories {
            writeln!(w, r#"    <Category name="{n}" description="{}"/>"#, esc(d)).unwrap();
        }
        writeln!(w, "  </LogCategories>").unwrap();
        let (start, stop, step) = self.default_experiment;
        writeln!(
            w,
            r#"  <DefaultExperiment startTime="{}" stopTime="{}" stepSize="{}"/>"#,
            num(start),
            num(stop),
            num(step)
        )
        .unwrap();
        writeln!(w, "  <ModelVariables>").unwrap();
        for (i, v) in self.vars.iter().enumerate() {
            writeln!(w, "    <!-- index {} -->", i + 1).unwrap();
            let initial = v
                .initial
                .map(|s| format!(r#" initial="{s}""#))
                .unwrap_or_default();
            writeln!(
                w,
                r#"    <ScalarVariable name="{}" valueReference="{}" description="{}" causality="{}" variability="{}"{initial}>"#,
                esc(v.name),
                v.vr,
                esc(&v.full_description()),
                v.causality,
                v.variability
            )
            .unwrap();
            let mut attrs = String::new();
            if let Some(u) = v.unit {
                write!(attrs, r#" unit="{}""#, esc(u)).unwrap();
            }
            let bound = |m: f64| {
                if v.ty == BaseType::Real {
                    num(m)
                } else {
                    format!("{}", m as i64)
                }
            };
            if let Some(m) = v.min {
                write!(attrs, r#" min="{}""#, bound(m)).unwrap();
            }
            if let Some(m) = v.max {
                write!(attrs, r#" max="{}""#, bound(m)).unwrap();
            }
            if let Some(s) = &v.start {
                let s = match (v.ty, s) {
                    (BaseType::Real, Start::Num(x)) => num(*x),
                    (BaseType::Integer, Start::Num(x)) => format!("{}", *x as i64),
                    (BaseType::Boolean, Start::Num(x)) => {
                        (if *x != 0.0 { "true" } else { "false" }).to_string()
                    }
                    (_, Start::Text(t)) => esc(t),
                    (BaseType::String, Start::Num(x)) => num(*x),
                };
                write!(attrs, r#" start="{s}""#).unwrap();
            }
            writeln!(w, "      <{}{attrs}/>", v.ty.name()).unwrap();
            writeln!(w, "    </ScalarVariable>").unwrap();
        }
        writeln!(w, "  </ModelVariables>").unwrap();
        writeln!(w, "  <ModelStructure>").unwrap();
        let outs = self.output_indices();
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

    /// The GUID: a 128-bit hash of the model description written with a placeholder.
    pub fn guid(&self) -> String {
        guid_of(&self.model_description_unhashed())
    }

    /// The model description written with the GUID placeholder (what
    /// [`guid`](Self::guid) hashes).
    pub fn model_description_unhashed(&self) -> String {
        self.model_description_with(GUID_PLACEHOLDER)
    }

    /// The complete modelDescription.xml with the given GUID (= [`guid`](Self::guid)).
    pub fn model_description(&self, guid: &str) -> String {
        self.model_description_with(guid)
    }

    /// `documentation/index.html`: the variable table as HTML, the choice
    /// lists and the model's behaviour section.
    pub fn documentation_html(&self, guid: &str) -> String {
        let mut h = String::new();
        let w = &mut h;
        let name = self.model_name;
        writeln!(
            w,
            "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{name}</title>"
        )
        .unwrap();
        writeln!(w, "<style>body{{font-family:sans-serif}}td,th{{border:1px solid #ccc;padding:2px 6px}}table{{border-collapse:collapse}}</style></head><body>").unwrap();
        writeln!(w, "<h1>{name}.fmu (FMI 2.0 Co-Simulation)</h1>").unwrap();
        writeln!(w, "<p>{}</p>", esc(self.description)).unwrap();
        writeln!(
            w,
            "<p>GUID <code>{guid}</code>. Generated from the variable table in <code>{}</code>.</p>",
            self.source
        )
        .unwrap();
        writeln!(w, "{}", self.table_markup(true)).unwrap();
        let choices: Vec<&VarInfo> = self.vars.iter().filter(|v| v.choices.is_some()).collect();
        if !choices.is_empty() {
            writeln!(w, "<h2>Choice parameters (Integer)</h2><ul>").unwrap();
            for v in choices {
                let items: Vec<String> = v
                    .choices
                    .unwrap_or(&[])
                    .iter()
                    .map(|(n, x, d)| format!("<b>{x}</b> = {n} ({})", esc(d)))
                    .collect();
                writeln!(w, "<li><code>{}</code>: {}</li>", v.name, items.join("; ")).unwrap();
            }
            writeln!(w, "</ul>").unwrap();
        }
        writeln!(w, "<h2>Behaviour</h2>{}", self.behaviour_html).unwrap();
        writeln!(w, "</body></html>").unwrap();
        h
    }

    /// The variable table as an HTML table (`html`) or a Markdown table.
    pub fn table_markup(&self, html: bool) -> String {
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
        for v in &self.vars {
            let f = |x: Option<f64>| x.map(num).unwrap_or_default();
            let start = match &v.start {
                Some(Start::Num(x)) => num(*x),
                Some(Start::Text(t)) => format!("\"{t}\""),
                None => String::new(),
            };
            let cells = [
                v.name.to_string(),
                v.vr.to_string(),
                v.ty.name().to_string(),
                v.causality.to_string(),
                v.variability.to_string(),
                v.unit.unwrap_or("").to_string(),
                start,
                f(v.min),
                f(v.max),
                v.full_description(),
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
}

/// FNV-1a, 64 bit, from a given offset basis (stable across Rust versions,
/// unlike `DefaultHasher`).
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

fn fnv1a(bytes: &[u8], basis: u64) -> u64 {
    bytes.iter().fold(basis, |h, b| {
        (h ^ *b as u64).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// Min and max of a choice list (the Integer's declared range).
pub fn choice_range(items: Choices) -> (f64, f64) {
    let lo = items.iter().map(|c| c.1).min().unwrap_or(0);
    let hi = items.iter().map(|c| c.1).max().unwrap_or(0);
    (lo as f64, hi as f64)
}
