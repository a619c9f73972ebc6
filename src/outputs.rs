//! THE output table: every quantity the simulator reports, described once.
//!
//! Each row has a name (`error.north`), a unit in datasheet units (deg,
//! arcmin, m, m/s, …), a description, an FMI-style kind (Real or Integer), a
//! stable number and a getter that returns the value *in that unit*. The
//! shells are mechanical mappings of this table:
//!
//! - the FMU's output variables (fmu/src/vars/output_rows.rs): name, unit, description,
//!   kind, and [`Output::id`] as the value reference;
//! - the CLI's results CSV ([`crate::runner::Record`]): one column per row,
//!   named by [`Output::column`] (`error.north` in m → `error_north_m`);
//! - the C API: `drins_output_*` queries the table by index, and the
//!   `drins_nav` / `drins_errors` structs are filled from its getters;
//! - Python reads the FMU's outputs from modelDescription.xml.
//!
//! Unit conversions of outputs happen here and nowhere else.

use crate::errors::NavErrors;
use crate::sim::{NavSolution, Simulator};
use crate::truth::LocalInputs;
use crate::units::{ARCMIN, DEG, DEG_PER_H};
use std::cell::OnceCell;

/// Value kind of an output (the FMI base type it maps to).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A continuous quantity (FMI Real).
    Real,
    /// A count or an index (FMI Integer); the getter returns a whole number.
    Integer,
}

/// One row of the output table.
#[derive(Clone, Copy)]
pub struct Output {
    /// Dotted name, `group.quantity` (the FMU variable name).
    pub name: &'static str,
    /// Stable number of the output, never reused: the FMU's value reference.
    pub id: u32,
    pub kind: Kind,
    /// Unit of the value the getter returns (None: a count or an index).
    pub unit: Option<&'static str>,
    pub description: &'static str,
    /// The value in [`unit`](Self::unit).
    pub get: fn(&View) -> f64,
}

/// What a getter reads: the simulator at its current tick, with the
/// navigation solution and the error set each computed at most once however
/// many outputs are read (build one view per record, not one per output).
pub struct View<'a> {
    sim: &'a Simulator,
    nav: OnceCell<NavSolution>,
    errors: OnceCell<NavErrors>,
    local: OnceCell<LocalInputs>,
}

impl<'a> View<'a> {
    pub fn new(sim: &'a Simulator) -> Self {
        View {
            sim,
            nav: OnceCell::new(),
            errors: OnceCell::new(),
            local: OnceCell::new(),
        }
    }
    pub fn sim(&self) -> &'a Simulator {
        self.sim
    }
    /// [`Simulator::nav`], computed on first use.
    pub fn nav(&self) -> &NavSolution {
        self.nav.get_or_init(|| self.sim.nav())
    }
    /// [`Simulator::local_nav`] of the same [`nav`](Self::nav), computed on first use.
    pub fn local(&self) -> &LocalInputs {
        self.local.get_or_init(|| self.sim.local_nav(self.nav()))
    }
    /// [`Simulator::errors`], computed on first use (from the same [`nav`](Self::nav)).
    pub fn errors(&self) -> &NavErrors {
        self.errors
            .get_or_init(|| self.sim.errors_given_nav(self.nav()))
    }
}

impl std::fmt::Debug for Output {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Output")
            .field("name", &self.name)
            .field("id", &self.id)
            .field("unit", &self.unit)
            .finish()
    }
}

impl Output {
    /// The value of this output for the simulator's current tick (several
    /// outputs: read them through one [`View`] with [`in_view`](Self::in_view)).
    pub fn value(&self, sim: &Simulator) -> f64 {
        (self.get)(&View::new(sim))
    }

    /// The value of this output in `view`.
    pub fn in_view(&self, view: &View) -> f64 {
        (self.get)(view)
    }

    /// The CSV column name: the name with `.` → `_`, then the unit as a
    /// suffix (`/` → `_per_`, `m/s` → `mps`): `error.v_east` → `error_v_east_mps`,
    /// `imu.gyro_x` → `imu_gyro_x_deg_per_h`, `reset.count` → `reset_count`.
    pub fn column(&self) -> String {
        let base = self.name.replace('.', "_");
        match self.unit {
            None => base,
            Some(u) => format!("{base}_{}", unit_suffix(u)),
        }
    }
}

/// A unit as a column-name suffix.
fn unit_suffix(unit: &str) -> String {
    match unit {
        "m/s" => "mps".into(),
        "m/s2" => "mps2".into(),
        u => u.replace('/', "_per_"),
    }
}

const fn real(
    name: &'static str,
    id: u32,
    unit: &'static str,
    description: &'static str,
    get: fn(&View) -> f64,
) -> Output {
    Output {
        name,
        id,
        kind: Kind::Real,
        unit: Some(unit),
        description,
        get,
    }
}

const fn integer(
    name: &'static str,
    id: u32,
    description: &'static str,
    get: fn(&View) -> f64,
) -> Output {
    Output {
        name,
        id,
        kind: Kind::Integer,
        unit: None,
        description,
        get,
    }
}

// Rows are named constants so that a shell filling a struct field can name
// the row it reads (`outputs::INS_LATITUDE.value(sim)`).
pub const INS_LATITUDE: Output = real("ins.latitude", 200, "deg", "INS latitude", |v| {
    v.nav().lat_rad / DEG
});
pub const INS_LONGITUDE: Output = real(
    "ins.longitude",
    201,
    "deg",
    "INS longitude in [-180, 180)",
    |v| v.nav().lon_rad / DEG,
);
pub const INS_HEIGHT: Output = real("ins.height", 202, "m", "INS height", |v| v.nav().h_m);
pub const INS_V_EAST: Output = real("ins.v_east", 203, "m/s", "INS velocity, east", |v| {
    v.nav().v_eb_n.x
});
pub const INS_V_NORTH: Output = real("ins.v_north", 204, "m/s", "INS velocity, north", |v| {
    v.nav().v_eb_n.y
});
pub const INS_V_UP: Output = real("ins.v_up", 205, "m/s", "INS velocity, up", |v| {
    v.nav().v_eb_n.z
});
pub const INS_ROLL: Output = real("ins.roll", 206, "deg", "INS vehicle roll", |v| {
    v.nav().euler.roll_rad / DEG
});
pub const INS_PITCH: Output = real("ins.pitch", 207, "deg", "INS vehicle pitch", |v| {
    v.nav().euler.pitch_rad / DEG
});
pub const INS_HEADING: Output = real(
    "ins.heading",
    208,
    "deg",
    "INS vehicle heading in [0, 360)",
    |v| v.nav().euler.heading_rad / DEG,
);
pub const ERROR_NORTH: Output = real(
    "error.north",
    210,
    "m",
    "Position error north (INS - truth)",
    |v| v.errors().north_m,
);
pub const ERROR_EAST: Output = real(
    "error.east",
    211,
    "m",
    "Position error east (INS - truth)",
    |v| v.errors().east_m,
);
pub const ERROR_UP: Output = real("error.up", 233, "m", "Height error (INS - truth)", |v| {
    v.errors().up_m
});
pub const ERROR_RADIAL: Output = real(
    "error.radial",
    212,
    "m",
    "Horizontal radial position error",
    |v| v.errors().radial_m,
);
pub const ERROR_DELTA_LATITUDE: Output = real(
    "error.delta_latitude",
    234,
    "arcmin",
    "Latitude error delta-L (INS - truth)",
    |v| v.errors().dlat_rad / ARCMIN,
);
pub const ERROR_DELTA_LONGITUDE: Output = real(
    "error.delta_longitude",
    235,
    "arcmin",
    "Longitude error delta-lambda (INS - truth)",
    |v| v.errors().dlon_rad / ARCMIN,
);
pub const ERROR_PHI_EAST: Output = real(
    "error.phi_east",
    213,
    "arcmin",
    "Attitude error phi_E",
    |v| v.errors().phi_n.x / ARCMIN,
);
pub const ERROR_PHI_NORTH: Output = real(
    "error.phi_north",
    214,
    "arcmin",
    "Attitude error phi_N",
    |v| v.errors().phi_n.y / ARCMIN,
);
pub const ERROR_PHI_UP: Output = real(
    "error.phi_up",
    215,
    "arcmin",
    "Attitude error phi_U (> 0: INS heading too large)",
    |v| v.errors().phi_n.z / ARCMIN,
);
pub const ERROR_PSI_EAST: Output = real(
    "error.psi_east",
    236,
    "arcmin",
    "Psi-angle error psi_E = phi_E - delta-theta_E (eq 8)",
    |v| v.errors().psi_n.x / ARCMIN,
);
pub const ERROR_PSI_NORTH: Output = real(
    "error.psi_north",
    237,
    "arcmin",
    "Psi-angle error psi_N = phi_N - delta-theta_N (eq 8)",
    |v| v.errors().psi_n.y / ARCMIN,
);
pub const ERROR_PSI_UP: Output = real(
    "error.psi_up",
    216,
    "arcmin",
    "Psi-angle error psi_U = phi_U - delta-theta_U",
    |v| v.errors().psi_n.z / ARCMIN,
);
pub const ERROR_ROLL: Output = real(
    "error.roll",
    238,
    "arcmin",
    "Vehicle roll error, INS - truth (wrapped to [-180, 180) deg)",
    |v| v.errors().roll_rad / ARCMIN,
);
pub const ERROR_PITCH: Output = real(
    "error.pitch",
    239,
    "arcmin",
    "Vehicle pitch error, INS - truth",
    |v| v.errors().pitch_rad / ARCMIN,
);
pub const ERROR_HEADING: Output = real(
    "error.heading",
    217,
    "arcmin",
    "Vehicle heading error, INS - truth",
    |v| v.errors().heading_rad / ARCMIN,
);
pub const ERROR_V_EAST: Output = real(
    "error.v_east",
    218,
    "m/s",
    "Velocity error east (INS - truth)",
    |v| v.errors().dv_n.x,
);
pub const ERROR_V_NORTH: Output = real(
    "error.v_north",
    219,
    "m/s",
    "Velocity error north (INS - truth)",
    |v| v.errors().dv_n.y,
);
pub const ERROR_V_UP: Output = real(
    "error.v_up",
    240,
    "m/s",
    "Velocity error up (INS - truth)",
    |v| v.errors().dv_n.z,
);
pub const TURNTABLE_INNER: Output = real(
    "turntable.inner",
    220,
    "deg",
    "Inner (azimuth) gimbal angle, encoder reading",
    |v| v.sim().gimbals_measured().inner_rad / DEG,
);
pub const TURNTABLE_OUTER: Output = real(
    "turntable.outer",
    221,
    "deg",
    "Outer (roll) gimbal angle, encoder reading",
    |v| v.sim().gimbals_measured().outer_rad / DEG,
);
pub const TURNTABLE_POSITION: Output = integer(
    "turntable.position",
    222,
    "Index of the current scheme position",
    |v| v.sim().gimbals_measured().position as f64,
);
pub const TPR_AZIMUTH_ESTIMATE: Output = real(
    "tpr.azimuth_estimate",
    223,
    "arcmin",
    "TPR azimuth error estimate of the last reset pair (0 before the first)",
    |v| v.sim().reset_state().azimuth_estimate_rad.unwrap_or(0.0) / ARCMIN,
);
pub const RESET_COUNT: Output = integer(
    "reset.count",
    224,
    "Number of position resets applied",
    |v| v.sim().reset_state().count as f64,
);
pub const RESET_LAST_TIME: Output = real(
    "reset.last_time",
    225,
    "s",
    "Time of the last reset (-1 before the first)",
    |v| v.sim().reset_state().last_reset_s.unwrap_or(-1.0),
);
pub const TRUTH_TRACKING_ERROR: Output = real(
    "truth.tracking_error",
    226,
    "m",
    "Distance of the internal truth from the last truth sample it reached",
    |v| v.sim().tracking_error_m(),
);
pub const IMU_GYRO_X: Output = real(
    "imu.gyro_x",
    227,
    "deg/h",
    "Mean measured angular rate over the last step, sensor x",
    |v| v.sim().imu_means().0.x / DEG_PER_H,
);
pub const IMU_GYRO_Y: Output = real(
    "imu.gyro_y",
    228,
    "deg/h",
    "Mean measured angular rate over the last step, sensor y",
    |v| v.sim().imu_means().0.y / DEG_PER_H,
);
pub const IMU_GYRO_Z: Output = real(
    "imu.gyro_z",
    229,
    "deg/h",
    "Mean measured angular rate over the last step, sensor z",
    |v| v.sim().imu_means().0.z / DEG_PER_H,
);
pub const IMU_ACCEL_X: Output = real(
    "imu.accel_x",
    230,
    "m/s2",
    "Mean measured specific force over the last step, sensor x",
    |v| v.sim().imu_means().1.x,
);
pub const IMU_ACCEL_Y: Output = real(
    "imu.accel_y",
    231,
    "m/s2",
    "Mean measured specific force over the last step, sensor y",
    |v| v.sim().imu_means().1.y,
);
pub const IMU_ACCEL_Z: Output = real(
    "imu.accel_z",
    232,
    "m/s2",
    "Mean measured specific force over the last step, sensor z",
    |v| v.sim().imu_means().1.z,
);

// The navigation solution in the local frame of `truth.frame` (NED or ENU
// axes from `origin.*`; the geodetic frame: ENU at the start point), for a
// controller that feeds it back instead of the true position.
pub const NAV_X: Output = real(
    "nav.x",
    250,
    "m",
    "INS position in the local frame of truth.frame: local_ned north; local_enu and geodetic east (from origin.*; geodetic: from the start point)",
    |v| v.local().x_m,
);
pub const NAV_Y: Output = real(
    "nav.y",
    251,
    "m",
    "INS position in the local frame: local_ned east; local_enu and geodetic north",
    |v| v.local().y_m,
);
pub const NAV_Z: Output = real(
    "nav.z",
    252,
    "m",
    "INS position in the local frame: local_ned down; local_enu and geodetic up",
    |v| v.local().z_m,
);
pub const NAV_ROLL: Output = real(
    "nav.roll",
    253,
    "rad",
    "INS roll in the local frame (Z-Y-X Euler angles of an FRD body in NED, of an FLU body in ENU)",
    |v| v.local().roll_rad,
);
pub const NAV_PITCH: Output = real(
    "nav.pitch",
    254,
    "rad",
    "INS pitch in the local frame (NED: nose up positive; ENU, FLU body: nose down positive)",
    |v| v.local().pitch_rad,
);
pub const NAV_YAW: Output = real(
    "nav.yaw",
    255,
    "rad",
    "INS yaw in the local frame in (-pi, pi] (NED: clockwise from north; ENU: counter-clockwise from east)",
    |v| v.local().yaw_rad,
);
pub const NAV_VX: Output = real(
    "nav.vx",
    256,
    "m/s",
    "INS velocity along the local x axis",
    |v| v.local().vx_mps,
);
pub const NAV_VY: Output = real(
    "nav.vy",
    257,
    "m/s",
    "INS velocity along the local y axis",
    |v| v.local().vy_mps,
);
pub const NAV_VZ: Output = real(
    "nav.vz",
    258,
    "m/s",
    "INS velocity along the local z axis",
    |v| v.local().vz_mps,
);

/// The table, in the order of the FMU's ModelVariables and the CSV columns.
pub static OUTPUTS: &[Output] = &[
    INS_LATITUDE,
    INS_LONGITUDE,
    INS_HEIGHT,
    INS_V_EAST,
    INS_V_NORTH,
    INS_V_UP,
    INS_ROLL,
    INS_PITCH,
    INS_HEADING,
    ERROR_NORTH,
    ERROR_EAST,
    ERROR_UP,
    ERROR_RADIAL,
    ERROR_DELTA_LATITUDE,
    ERROR_DELTA_LONGITUDE,
    ERROR_PHI_EAST,
    ERROR_PHI_NORTH,
    ERROR_PHI_UP,
    ERROR_PSI_EAST,
    ERROR_PSI_NORTH,
    ERROR_PSI_UP,
    ERROR_ROLL,
    ERROR_PITCH,
    ERROR_HEADING,
    ERROR_V_EAST,
    ERROR_V_NORTH,
    ERROR_V_UP,
    TURNTABLE_INNER,
    TURNTABLE_OUTER,
    TURNTABLE_POSITION,
    TPR_AZIMUTH_ESTIMATE,
    RESET_COUNT,
    RESET_LAST_TIME,
    TRUTH_TRACKING_ERROR,
    IMU_GYRO_X,
    IMU_GYRO_Y,
    IMU_GYRO_Z,
    IMU_ACCEL_X,
    IMU_ACCEL_Y,
    IMU_ACCEL_Z,
    NAV_X,
    NAV_Y,
    NAV_Z,
    NAV_ROLL,
    NAV_PITCH,
    NAV_YAW,
    NAV_VX,
    NAV_VY,
    NAV_VZ,
];

/// Looks an output up by name.
pub fn by_name(name: &str) -> Option<&'static Output> {
    OUTPUTS.iter().find(|o| o.name == name)
}

/// Every output's value, in table order.
pub fn values(sim: &Simulator) -> Vec<f64> {
    let view = View::new(sim);
    OUTPUTS.iter().map(|o| o.in_view(&view)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn names_ids_and_columns_are_unique() {
        let mut names = HashSet::new();
        let mut ids = HashSet::new();
        let mut cols = HashSet::new();
        for o in OUTPUTS {
            assert!(names.insert(o.name), "duplicate name {}", o.name);
            assert!(ids.insert(o.id), "duplicate id {}", o.id);
            assert!(cols.insert(o.column()), "duplicate column {}", o.column());
            assert_eq!(o.unit.is_none(), o.kind == Kind::Integer, "{}", o.name);
        }
    }

    #[test]
    fn columns_follow_the_name_and_unit_rule() {
        let col = |n: &str| by_name(n).unwrap().column();
        assert_eq!(col("error.north"), "error_north_m");
        assert_eq!(col("ins.latitude"), "ins_latitude_deg");
        assert_eq!(col("error.v_east"), "error_v_east_mps");
        assert_eq!(col("error.phi_up"), "error_phi_up_arcmin");
        assert_eq!(col("reset.count"), "reset_count");
        assert_eq!(col("imu.gyro_x"), "imu_gyro_x_deg_per_h");
        assert_eq!(col("imu.accel_x"), "imu_accel_x_mps2");
    }

    #[test]
    fn getters_return_the_core_errors_in_the_declared_units() {
        use crate::truth::TruthSample;
        let cfg = crate::SimConfig {
            seed: 5,
            ..Default::default()
        };
        let s0 = TruthSample::stationary(
            0.0,
            30.0 * DEG,
            114.0 * DEG,
            10.0,
            crate::attitude::Euler {
                roll_rad: 0.0,
                pitch_rad: 0.0,
                heading_rad: 0.0,
            },
        );
        let mut sim = Simulator::new(&cfg, &s0).unwrap();
        sim.advance_to(&TruthSample { t_s: 600.0, ..s0 }).unwrap();
        let e = sim.errors();
        let v = |n: &str| by_name(n).unwrap().value(&sim);
        assert_eq!(v("error.up"), e.up_m);
        assert_eq!(v("error.v_up"), e.dv_n.z);
        assert_eq!(v("error.psi_east"), e.psi_n.x / ARCMIN);
        assert_eq!(v("error.psi_north"), e.psi_n.y / ARCMIN);
        assert_eq!(v("error.delta_latitude"), e.dlat_rad / ARCMIN);
        assert_eq!(v("error.delta_longitude"), e.dlon_rad / ARCMIN);
        // Roll and pitch errors are INS minus truth.
        let t = crate::attitude::euler_from_q_b_n(&sim.truth_state().q_b_n);
        let n = sim.nav().euler;
        assert!((v("error.pitch") - (n.pitch_rad - t.pitch_rad) / ARCMIN).abs() < 1e-12);
        assert!(
            (v("error.roll") - crate::attitude::wrap_pi(n.roll_rad - t.roll_rad) / ARCMIN).abs()
                < 1e-12
        );
        assert!(e.up_m != 0.0 && e.pitch_rad != 0.0, "{e:?}");
    }
}
