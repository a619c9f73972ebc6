//! The committed modelDescription/modelDescription.xml and the variable table
//! of fmu/README.md must equal what the variable table generates. The tests
//! only compare; `cargo xtask generate` writes both.

use std::path::PathBuf;

fn committed() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../modelDescription/modelDescription.xml")
}

#[test]
fn committed_model_description_is_up_to_date() {
    let generated = drins_fmu::xml::model_description();
    let path = committed();
    let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
    if on_disk != generated {
        let line = on_disk
            .lines()
            .zip(generated.lines())
            .position(|(a, b)| a != b)
            .map(|i| i + 1);
        panic!(
            "{} is stale (first differing line {:?}); regenerate it with `cargo xtask generate` and commit it",
            path.display(),
            line
        );
    }
}

#[test]
fn guid_is_in_the_xml_and_depends_on_the_table() {
    let xml = drins_fmu::xml::model_description();
    let guid = drins_fmu::xml::guid();
    assert!(xml.contains(&format!("guid=\"{guid}\"")));
    assert_eq!(guid.len(), 38);
    // The GUID is the hash of the description itself (written with a
    // placeholder), so any change of a row changes it: a renamed variable, a
    // changed unit, range or start value.
    let body = drins_fmu::xml::model_description_unhashed();
    assert_eq!(drins_fmu::xml::guid_of(&body), guid);
    let first = drins_fmu::vars::VARS[0].name;
    for changed in [
        body.replacen(
            &format!("name=\"{first}\""),
            &format!("name=\"{first}_\""),
            1,
        ),
        body.replacen("unit=\"deg\"", "unit=\"rad\"", 1),
        body.replacen("<ScalarVariable", "<ScalarVariable ", 1),
    ] {
        assert_ne!(changed, body, "the edit must change the description");
        assert_ne!(drins_fmu::xml::guid_of(&changed), guid);
    }
}

#[test]
fn model_structure_lists_every_output_once_in_order() {
    let xml = drins_fmu::xml::model_description();
    let outs = drins_fmu::xml::output_indices();
    let n_out = drins_fmu::vars::VARS
        .iter()
        .filter(|v| v.causality() == drins_fmu::vars::Causality::Output)
        .count();
    assert_eq!(outs.len(), n_out);
    assert!(outs.windows(2).all(|w| w[0] < w[1]));
    assert_eq!(xml.matches("<Unknown ").count(), 2 * n_out);
    // Element order required by the schema.
    let order = [
        "<CoSimulation",
        "<UnitDefinitions",
        "<LogCategories",
        "<DefaultExperiment",
        "<ModelVariables",
        "<ModelStructure",
    ];
    let pos: Vec<usize> = order
        .iter()
        .map(|e| xml.find(e).unwrap_or_else(|| panic!("{e} missing")))
        .collect();
    assert!(pos.windows(2).all(|w| w[0] < w[1]));
}

#[test]
fn readme_variable_table_is_up_to_date() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("README.md");
    let text = std::fs::read_to_string(&path).unwrap();
    let (begin, end) = ("<!-- BEGIN VARIABLES -->\n", "<!-- END VARIABLES -->");
    let i = text.find(begin).expect("BEGIN marker") + begin.len();
    let j = text.find(end).expect("END marker");
    let table = drins_fmu::xml::table_markup(false);
    assert!(
        text[i..j] == table,
        "fmu/README.md variable table is stale; regenerate it with `cargo xtask generate` and commit it"
    );
}

#[test]
fn choices_are_integers_with_range_and_value_list() {
    // libcosim and ecos drop Enumeration variables (docs/fmu-contract.md#build-and-archive).
    let xml = drins_fmu::xml::model_description();
    assert!(!xml.contains("<Enumeration") && !xml.contains("declaredType"));
    for (name, range, item) in [
        (
            "turntable.scheme",
            r#"<Integer min="0" max="2" start="2"/>"#,
            "dual_axis_16 = 2",
        ),
        (
            "reset.method",
            r#"<Integer min="0" max="5" start="0"/>"#,
            "tpr = 2",
        ),
    ] {
        let at = xml
            .find(&format!(r#"name="{name}""#))
            .unwrap_or_else(|| panic!("{name}"));
        let elem = &xml[at..at + xml[at..].find("</ScalarVariable>").unwrap()];
        assert!(elem.contains(range), "{elem}");
        assert!(elem.contains(item), "{elem}");
    }
    let doc = drins_fmu::xml::documentation_html();
    assert!(doc.contains("<code>reset.method</code>") && doc.contains("= tpr"));
}
