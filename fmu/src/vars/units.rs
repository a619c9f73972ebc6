//! The units of the FMU's variables (UnitDefinitions): SI exponents and
//! display units.

use super::*;

pub use drins_fmi2_shell::xml::Unit;

const fn exps(m: i32, s: i32, rad: i32) -> [i32; 8] {
    [0, m, s, 0, 0, 0, 0, rad]
}

pub static UNITS: &[Unit] = &[
    Unit {
        name: "deg",
        base: Some((exps(0, 0, 1), DEG)),
        display: &[("rad", DEG)],
    },
    Unit {
        name: "arcmin",
        base: Some((exps(0, 0, 1), ARCMIN)),
        display: &[("deg", 1.0 / 60.0), ("arcsec", 60.0)],
    },
    Unit {
        name: "arcsec",
        base: Some((exps(0, 0, 1), drins::units::ARCSEC)),
        display: &[],
    },
    Unit {
        name: "rad",
        base: Some((exps(0, 0, 1), 1.0)),
        display: &[("deg", 1.0 / DEG)],
    },
    Unit {
        name: "m",
        base: Some((exps(1, 0, 0), 1.0)),
        display: &[("km", 1e-3)],
    },
    Unit {
        name: "m/s",
        base: Some((exps(1, -1, 0), 1.0)),
        display: &[("km/h", 3.6), ("kn", 3600.0 / 1852.0)],
    },
    Unit {
        name: "m/s2",
        base: Some((exps(1, -2, 0), 1.0)),
        display: &[("ug", 1.0 / drins::units::UG)],
    },
    Unit {
        name: "s",
        base: Some((exps(0, 1, 0), 1.0)),
        display: &[("h", 1.0 / 3600.0)],
    },
    Unit {
        name: "h",
        base: Some((exps(0, 1, 0), 3600.0)),
        display: &[],
    },
    Unit {
        name: "Hz",
        base: Some((exps(0, -1, 0), 1.0)),
        display: &[],
    },
    Unit {
        name: "deg/s",
        base: Some((exps(0, -1, 1), DEG)),
        display: &[],
    },
    Unit {
        name: "deg/s2",
        base: Some((exps(0, -2, 1), DEG)),
        display: &[],
    },
    Unit {
        name: "deg/h",
        base: Some((exps(0, -1, 1), DEG_PER_H)),
        display: &[],
    },
    Unit {
        name: "deg/h0.5",
        base: None,
        display: &[],
    },
    Unit {
        name: "deg/h/g",
        base: Some((exps(-1, 1, 1), drins::units::DEG_PER_H_PER_G)),
        display: &[],
    },
    Unit {
        name: "ug",
        base: Some((exps(1, -2, 0), drins::units::UG)),
        display: &[],
    },
    Unit {
        name: "ug/Hz0.5",
        base: None,
        display: &[],
    },
    Unit {
        name: "ppm",
        base: Some(([0; 8], 1e-6)),
        display: &[],
    },
];
