//! The FMI 3.0 description of DualAxisINS: the committed
//! modelDescription/fmi3/DualAxisINS.xml equals what the table generates
//! (`cargo xtask fmu` rewrites it, so does `UPDATE_MODEL_DESCRIPTION=1 cargo
//! test -p drins-fmu --test model_description3`), the FMI 3.0 additions fit
//! the table, and the instantiationToken is the hash of the description.

use drins_fmu::xml;
use std::path::PathBuf;

#[test]
fn committed_fmi3_model_description_is_up_to_date() {
    let path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../modelDescription/fmi3/DualAxisINS.xml");
    drins_fmi2_shell::xml::check_committed(&path, &xml::fmi3_model_description()).unwrap();
}

#[test]
fn the_fmi3_additions_fit_the_table_and_the_token_hashes_the_description() {
    let id = drins_fmu::vars::identity();
    id.check_fmi3().unwrap();
    let md = xml::fmi3_model_description();
    let token = xml::instantiation_token();
    assert_eq!(token.len(), 38);
    assert_ne!(token, xml::guid());
    assert!(md.contains(&format!(r#"instantiationToken="{token}""#)));
    assert_eq!(xml::guid_of(&id.fmi3_model_description_unhashed()), token);
    for needle in [
        r#"<Clock name="fix.clock" valueReference="16""#,
        r#"name="fix.latitude" valueReference="10""#,
        r#"clocks="16""#,
        r#"<Float64 name="time" valueReference="1000""#,
        r#"name="reset.method" valueReference="#,
        r#"providesIntermediateUpdate="true""#,
    ] {
        assert!(md.contains(needle), "{needle}");
    }
    // Every continuous input takes intermediate updates, nothing else does.
    assert_eq!(
        md.matches(r#"intermediateUpdate="true""#).count(),
        id.n_continuous_inputs()
    );
    assert_eq!(
        md.matches(r#"clocks="16""#).count(),
        2,
        "fix.latitude and fix.longitude"
    );
}
