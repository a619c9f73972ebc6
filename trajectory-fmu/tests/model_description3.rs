//! The FMI 3.0 description of Trajectory: the committed
//! modelDescription/fmi3/Trajectory.xml equals what the table generates
//! (`cargo xtask fmu` rewrites it, so does `UPDATE_MODEL_DESCRIPTION=1 cargo
//! test -p drins-trajectory-fmu --test model_description3`), with its
//! String parameter and no input.

use std::path::PathBuf;

#[test]
fn committed_fmi3_model_description_is_up_to_date() {
    let id = drins_trajectory_fmu::vars::identity();
    id.check_fmi3().unwrap();
    let md = id.fmi3_model_description();
    let path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../modelDescription/fmi3/Trajectory.xml");
    drins_fmi2_shell::xml::check_committed(&path, &md).unwrap();
    assert!(md.contains(r#"<String name="trajectory.file" valueReference="101""#));
    assert!(md.contains(r#"<Int32 name="trajectory.kind" valueReference="100""#));
    assert!(
        md.contains(r#"providesIntermediateUpdate="false""#),
        "no input to update"
    );
    assert!(!md.contains("<Clock"));
}
