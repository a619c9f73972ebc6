//! The FMI 3.0 writer of the one description: modelDescription.xml (from the
//! same [`Identity`] and table rows as FMI 2.0, with the same names, value
//! references, units, ranges, descriptions and start values), the
//! instantiationToken (the GUID derivation over this description) and
//! documentation/index.html.
//!
//! Types: Real → `Float64`, Integer and choices → `Int32` (with min/max and
//! the value list in the description, as in FMI 2.0), `Boolean`, `String`
//! (start value as a `<Start>` child). Added to the table's rows: the
//! independent variable `time` and the input clocks ([`Fmi3`]), with the
//! variables they clock written `clocks="…"`. Continuous inputs are
//! `intermediateUpdate="true"` when the model takes input derivatives
//! (`providesIntermediateUpdate`). ModelStructure: one `<Output>` per output
//! (no direct feedthrough: `dependencies=""`) and one `<InitialUnknown>` per
//! output (all are `initial="calculated"`; dependencies not given: they may
//! depend on every parameter and input at initialization).

use super::Fmi3;
use crate::model::{GuidText, Identity};
use crate::table::{Causality, Type};
use crate::xml::{esc, guid_of, start_value, value_attrs, LOG_CATEGORIES, LOG_CATEGORIES_FMI3};
use std::fmt::Write;

const TOKEN_PLACEHOLDER: &str = "@TOKEN@";

impl<M: Fmi3> Identity<M> {
    /// The instantiationToken: the GUID derivation ([`guid_of`]) over the
    /// FMI 3.0 description written with a placeholder (computed once).
    pub fn instantiation_token(&self) -> &str {
        self.guid
            .1
            .get_or_init(|| GuidText::new(&guid_of(&self.fmi3_model_description_unhashed())))
            .as_str()
    }

    /// The FMI 3.0 description with the token placeholder (what the token hashes).
    pub fn fmi3_model_description_unhashed(&self) -> String {
        self.fmi3_model_description_with(TOKEN_PLACEHOLDER)
    }

    /// The complete FMI 3.0 modelDescription.xml.
    pub fn fmi3_model_description(&self) -> String {
        self.fmi3_model_description_with(self.instantiation_token())
    }

    /// The clocks that clock a row, as the `clocks` attribute's value.
    fn clocks_of(name: &str) -> Option<String> {
        let vrs: Vec<String> = M::INPUT_CLOCKS
            .iter()
            .filter(|c| c.clocked.contains(&name))
            .map(|c| c.vr.to_string())
            .collect();
        (!vrs.is_empty()).then(|| vrs.join(" "))
    }

    fn fmi3_model_description_with(&self, token: &str) -> String {
        let mut x = String::new();
        let w = &mut x;
        self.write_generated_comment(w);
        writeln!(
            w,
            r#"<fmiModelDescription fmiVersion="3.0" modelName="{}" instantiationToken="{token}" description="{}" generationTool="{}" variableNamingConvention="structured">"#,
            self.model_name,
            esc(self.description),
            esc(self.generation_tool)
        )
        .unwrap();
        writeln!(
            w,
            r#"  <CoSimulation modelIdentifier="{}" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="{}" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true" providesEvaluateDiscreteStates="false"/>"#,
            self.model_identifier, self.can_interpolate_inputs
        )
        .unwrap();
        // The shell's categories in FMI 3.0's words, the model's own as they are.
        let categories: Vec<(&str, &str)> = self
            .log_categories
            .iter()
            .enumerate()
            .map(
                |(i, c)| match (LOG_CATEGORIES.get(i), LOG_CATEGORIES_FMI3.get(i)) {
                    (Some(two), Some(three)) if two == c => *three,
                    _ => *c,
                },
            )
            .collect();
        self.write_units_categories_experiment(w, &categories);
        writeln!(w, "  <ModelVariables>").unwrap();
        writeln!(
            w,
            r#"    <Float64 name="time" valueReference="{}" description="Simulation time" causality="independent" variability="continuous"/>"#,
            M::TIME_VR
        )
        .unwrap();
        for c in M::INPUT_CLOCKS {
            writeln!(
                w,
                r#"    <Clock name="{}" valueReference="{}" description="{}" causality="input" variability="discrete" intervalVariability="triggered"/>"#,
                esc(c.name),
                c.vr,
                esc(c.description)
            )
            .unwrap();
        }
        for (i, v) in self.vars.0.iter().enumerate() {
            let mut attrs = self.variable_attrs(i, v);
            if v.is_continuous_input() && self.can_interpolate_inputs {
                attrs.push_str(r#" intermediateUpdate="true""#);
            }
            if let Some(clocks) = Self::clocks_of(v.name) {
                write!(attrs, r#" clocks="{clocks}""#).unwrap();
            }
            attrs.push_str(&value_attrs(v));
            let ty = v.ty.name_in(crate::lifecycle::FmiVersion::Fmi3);
            match (v.ty, start_value(v)) {
                (Type::String, Some(s)) => {
                    writeln!(w, r#"    <{ty} {attrs}>"#).unwrap();
                    writeln!(w, r#"      <Start value="{s}"/>"#).unwrap();
                    writeln!(w, "    </{ty}>").unwrap();
                }
                (_, Some(s)) => writeln!(w, r#"    <{ty} {attrs} start="{s}"/>"#).unwrap(),
                (_, None) => writeln!(w, r#"    <{ty} {attrs}/>"#).unwrap(),
            }
        }
        writeln!(w, "  </ModelVariables>").unwrap();
        writeln!(w, "  <ModelStructure>").unwrap();
        let outputs: Vec<u32> = self
            .vars
            .0
            .iter()
            .filter(|v| v.causality() == Causality::Output)
            .map(|v| v.vr)
            .collect();
        for vr in &outputs {
            writeln!(w, r#"    <Output valueReference="{vr}" dependencies=""/>"#).unwrap();
        }
        for vr in &outputs {
            writeln!(w, r#"    <InitialUnknown valueReference="{vr}"/>"#).unwrap();
        }
        writeln!(w, "  </ModelStructure>").unwrap();
        writeln!(w, "</fmiModelDescription>").unwrap();
        x
    }

    /// `documentation/index.html` of the FMI 3.0 archive: the variable
    /// table, what FMI 3.0 adds to it, the choice lists and the behaviour.
    pub fn fmi3_documentation_html(&self) -> String {
        let mut extra = format!(
            "<h2>FMI 3.0</h2><p>The variables above, with Real as <code>Float64</code> and Integer as <code>Int32</code>, plus <code>time</code> (vr {}, the independent variable)",
            M::TIME_VR
        );
        for c in M::INPUT_CLOCKS {
            write!(
                extra,
                " and the input clock <code>{}</code> (vr {}, triggered; it clocks {}): {}",
                esc(c.name),
                c.vr,
                c.clocked
                    .iter()
                    .map(|n| format!("<code>{}</code>", esc(n)))
                    .collect::<Vec<_>>()
                    .join(", "),
                esc(c.description)
            )
            .unwrap();
        }
        extra.push_str(".</p>\n");
        if self.can_interpolate_inputs {
            extra.push_str("<p>No input derivatives in FMI 3.0: give the continuous inputs at the end of each step in the intermediate update that fmi3DoStep(t, h) asks for at t + h (providesIntermediateUpdate), or use small steps.</p>\n");
        }
        self.documentation_for(
            "FMI 3.0",
            &format!(
                "instantiationToken <code>{}</code>",
                self.instantiation_token()
            ),
            &extra,
        )
    }
}
