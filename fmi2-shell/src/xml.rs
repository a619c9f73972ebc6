//! Generates `modelDescription.xml`, the GUID, `documentation/index.html`
//! and the Markdown variable table from a model's [`Identity`] and its
//! variable table ([`crate::table`]). The GUID is a hash of the XML written
//! with a placeholder GUID, so it changes whenever anything in it changes.

use crate::model::{GuidText, Identity, Model};
use crate::table::{Causality, Type, Var};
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

/// [`LOG_CATEGORIES`] as the FMI 3.0 description writes them (FMI 3.0
/// logs a category only when it is on).
pub static LOG_CATEGORIES_FMI3: &[(&str, &str)] = &[
    ("logStatusError", "Calls that return fmi3Error or fmi3Fatal"),
    ("logStatusWarning", "Calls that return fmi3Warning"),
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

/// A start value as the writers print it.
enum Start {
    Num(f64),
    Text(String),
}

/// The start value of a row: a parameter's or input's default.
fn start_of<M: Model>(v: &Var<M>) -> Option<Start> {
    v.start()
        .map(Start::Num)
        .or_else(|| v.start_text().map(Start::Text))
}

pub(crate) fn esc(s: &str) -> String {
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

/// ` unit=".." min=".." max=".."` of a row (as both versions write them;
/// Integer bounds without a decimal point).
pub(crate) fn value_attrs<M: Model>(v: &Var<M>) -> String {
    let mut attrs = String::new();
    if let Some(u) = v.unit {
        write!(attrs, r#" unit="{}""#, esc(u)).unwrap();
    }
    let bound = |m: f64| {
        if v.ty == Type::Real {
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
    attrs
}

/// The start value of a row as both versions write it (escaped), if any.
pub(crate) fn start_value<M: Model>(v: &Var<M>) -> Option<String> {
    Some(match (v.ty, start_of(v)?) {
        (Type::Real, Start::Num(x)) => num(x),
        (Type::Integer | Type::Choice(_), Start::Num(x)) => format!("{}", x as i64),
        (Type::Boolean, Start::Num(x)) => (if x != 0.0 { "true" } else { "false" }).to_string(),
        (_, Start::Text(t)) => esc(&t),
        (Type::String, Start::Num(x)) => num(x),
    })
}

impl<M: Model> Identity<M> {
    /// The 1-based indices (position in ModelVariables) of the outputs.
    pub fn output_indices(&self) -> Vec<usize> {
        self.vars
            .0
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality() == Causality::Output)
            .map(|(i, _)| i + 1)
            .collect()
    }

    /// The "generated from" comment both versions' descriptions start with.
    pub(crate) fn write_generated_comment(&self, w: &mut String) {
        writeln!(w, r#"<?xml version="1.0" encoding="UTF-8"?>"#).unwrap();
        writeln!(
            w,
            "<!-- Generated from the variable table in {} by `cargo xtask fmu`. Do not edit. -->",
            self.source
        )
        .unwrap();
    }

    /// UnitDefinitions, LogCategories (`categories`: the model's, or their
    /// FMI 3.0 wording) and DefaultExperiment (the same in FMI 2.0 and 3.0).
    pub(crate) fn write_units_categories_experiment(
        &self,
        w: &mut String,
        categories: &[(&str, &str)],
    ) {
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
        for (n, d) in categories {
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
    }

    /// The attributes of a row both versions write: name, value reference,
    /// description, causality, variability, initial.
    pub(crate) fn variable_attrs(&self, index: usize, v: &Var<M>) -> String {
        let initial = v
            .initial()
            .map(|s| format!(r#" initial="{s}""#))
            .unwrap_or_default();
        format!(
            r#"name="{}" valueReference="{}" description="{}" causality="{}" variability="{}"{initial}"#,
            esc(v.name),
            v.vr,
            esc(&self.description_of(index, v)),
            v.causality().name(),
            v.variability()
        )
    }

    fn model_description_with(&self, guid: &str) -> String {
        let mut x = String::new();
        let w = &mut x;
        self.write_generated_comment(w);
        writeln!(
            w,
            r#"<fmiModelDescription fmiVersion="2.0" modelName="{}" guid="{guid}" description="{}" generationTool="{}" variableNamingConvention="structured">"#,
            self.model_name,
            esc(self.description),
            esc(self.generation_tool)
        )
        .unwrap();
        writeln!(
            w,
            r#"  <CoSimulation modelIdentifier="{}" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="{}" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>"#,
            self.model_identifier, self.can_interpolate_inputs
        )
        .unwrap();
        self.write_units_categories_experiment(w, self.log_categories);
        writeln!(w, "  <ModelVariables>").unwrap();
        for (i, v) in self.vars.0.iter().enumerate() {
            writeln!(w, "    <!-- index {} -->", i + 1).unwrap();
            writeln!(w, r#"    <ScalarVariable {}>"#, self.variable_attrs(i, v)).unwrap();
            let mut attrs = value_attrs(v);
            if let Some(s) = start_value(v) {
                write!(attrs, r#" start="{s}""#).unwrap();
            }
            writeln!(w, "      <{}{attrs}/>", v.ty.family()).unwrap();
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

    /// The GUID: a 128-bit hash of the model description written with a
    /// placeholder (computed once).
    pub fn guid(&self) -> &str {
        self.guid
            .0
            .get_or_init(|| GuidText::new(&guid_of(&self.model_description_unhashed())))
            .as_str()
    }

    /// The model description written with the GUID placeholder (what
    /// [`guid`](Self::guid) hashes).
    pub fn model_description_unhashed(&self) -> String {
        self.model_description_with(GUID_PLACEHOLDER)
    }

    /// The complete modelDescription.xml.
    pub fn model_description(&self) -> String {
        self.model_description_with(self.guid())
    }

    /// `documentation/index.html`: the variable table as HTML, the choice
    /// lists and the model's behaviour section.
    pub fn documentation_html(&self) -> String {
        self.documentation_for("FMI 2.0", &format!("GUID <code>{}</code>", self.guid()), "")
    }

    /// The documentation of one version: `version` in the title, `id` (the
    /// GUID or instantiationToken as HTML) and `extra` HTML after the table.
    pub(crate) fn documentation_for(&self, version: &str, id: &str, extra: &str) -> String {
        let mut h = String::new();
        let w = &mut h;
        let name = self.model_name;
        writeln!(
            w,
            "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{name}</title>"
        )
        .unwrap();
        writeln!(w, "<style>body{{font-family:sans-serif}}td,th{{border:1px solid #ccc;padding:2px 6px}}table{{border-collapse:collapse}}</style></head><body>").unwrap();
        writeln!(w, "<h1>{name}.fmu ({version} Co-Simulation)</h1>").unwrap();
        writeln!(w, "<p>{}</p>", esc(self.description)).unwrap();
        writeln!(
            w,
            "<p>{id}. Generated from the variable table in <code>{}</code>.</p>",
            self.source
        )
        .unwrap();
        writeln!(w, "{}", self.table_markup(true)).unwrap();
        w.push_str(extra);
        let choices: Vec<(&Var<M>, _)> = self
            .vars
            .0
            .iter()
            .filter_map(|v| Some((v, v.ty.choices()?)))
            .collect();
        if !choices.is_empty() {
            writeln!(w, "<h2>Choice parameters (Integer)</h2><ul>").unwrap();
            for (v, items) in choices {
                let items: Vec<String> = items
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
        for (i, v) in self.vars.0.iter().enumerate() {
            let f = |x: Option<f64>| x.map(num).unwrap_or_default();
            let start = match start_of(v) {
                Some(Start::Num(x)) => num(x),
                Some(Start::Text(t)) => format!("\"{t}\""),
                None => String::new(),
            };
            let cells = [
                v.name.to_string(),
                v.vr.to_string(),
                v.ty.family().to_string(),
                v.causality().name().to_string(),
                v.variability().to_string(),
                v.unit.unwrap_or("").to_string(),
                start,
                f(v.min),
                f(v.max),
                self.description_of(i, v),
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

/// Compares a committed model description with the generated one (with
/// `UPDATE_MODEL_DESCRIPTION` set, writes it first): the error names the
/// file and the first line that differs.
pub fn check_committed(path: &std::path::Path, generated: &str) -> crate::R {
    if std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_some() {
        std::fs::write(path, generated).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    let on_disk = std::fs::read_to_string(path).unwrap_or_default();
    if on_disk == generated {
        return Ok(());
    }
    let line = on_disk
        .lines()
        .chain(std::iter::repeat(""))
        .zip(generated.lines())
        .position(|(a, b)| a != b)
        .map_or(on_disk.lines().count(), |i| i + 1);
    Err(format!(
        "{} is stale (first differing line {line}); regenerate with cargo xtask fmu or UPDATE_MODEL_DESCRIPTION=1 cargo test",
        path.display()
    ))
}

/// The GUID of a model description body: two FNV-1a-64 hashes with different
/// offset bases, printed as `{8-4-4-4-12}` hex digits.
pub fn guid_of(body: &str) -> String {
    let hash = |basis| {
        let mut h = Fnv1a(basis);
        h.update(body.as_bytes());
        h.0
    };
    let a = hash(Fnv1a::BASIS);
    let b = hash(0x6c62_272e_07bb_0142);
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

/// FNV-1a, 64 bit, fed in pieces: stable across Rust versions, unlike
/// `DefaultHasher` (the GUID, and content hashes a model keeps in its state).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Fnv1a(pub u64);

impl Fnv1a {
    /// The standard offset basis.
    pub const BASIS: u64 = 0xcbf2_9ce4_8422_2325;

    pub fn update(&mut self, bytes: &[u8]) {
        self.0 = bytes.iter().fold(self.0, |h, b| {
            (h ^ *b as u64).wrapping_mul(0x0000_0100_0000_01b3)
        });
    }
}

impl Default for Fnv1a {
    fn default() -> Self {
        Fnv1a(Fnv1a::BASIS)
    }
}
