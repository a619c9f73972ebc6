//! The committed modelDescription/Trajectory.xml must equal what the
//! variable table generates. The test only compares; `cargo xtask generate`
//! writes it.

use std::path::PathBuf;

#[test]
fn committed_model_description_is_up_to_date() {
    let generated = drins_trajectory_fmu::vars::model_description();
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../modelDescription/Trajectory.xml");
    let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        on_disk == generated,
        "{} is stale; regenerate it with `cargo xtask generate` and commit it",
        path.display()
    );
}

#[test]
fn outputs_carry_the_ins_input_names_and_kind_is_an_integer() {
    let xml = drins_trajectory_fmu::vars::model_description();
    for n in [
        "truth.latitude",
        "truth.longitude",
        "truth.height",
        "truth.v_east",
        "truth.v_north",
        "truth.v_up",
        "truth.roll",
        "truth.pitch",
        "truth.heading",
        "fix.latitude",
        "fix.longitude",
        "fix.valid",
    ] {
        let at = xml
            .find(&format!(r#"name="{n}""#))
            .unwrap_or_else(|| panic!("{n}"));
        assert!(xml[at..at + 400].contains(r#"causality="output""#), "{n}");
        // The same name is an input of DualAxisINS.
        assert!(
            ins_inputs().contains(&n.to_string()),
            "{n} is not a DualAxisINS input"
        );
    }
    // trajectory.kind ranges over the core's registry of trajectories.
    let values = drins::truth::routes::KINDS.iter().map(|k| k.value);
    let (lo, hi) = (values.clone().min().unwrap(), values.max().unwrap());
    assert!(xml.contains(&format!(r#"<Integer min="{lo}" max="{hi}" start="0"/>"#)));
    assert!(!xml.contains("<Enumeration"));
}

/// DualAxisINS's input names, read from its committed model description.
fn ins_inputs() -> Vec<String> {
    let p =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../modelDescription/modelDescription.xml");
    let xml = std::fs::read_to_string(p).unwrap();
    xml.split("<ScalarVariable name=\"")
        .skip(1)
        .filter(|s| s[..s.find('>').unwrap()].contains(r#"causality="input""#))
        .map(|s| s[..s.find('"').unwrap()].to_string())
        .collect()
}
