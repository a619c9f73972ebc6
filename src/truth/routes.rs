//! The project's named trajectories, **defined once**: the Wuhan–Kaifeng
//! land-vehicle route of the paper's field test (§5) and the East China Sea
//! ship. The CLI (`[truth] kind = "wuhan_kaifeng"` / `"ship"`), the C API
//! (same JSON), `Trajectory.fmu` (`trajectory.kind` = 1 / 2) and the SSP
//! packages all build their truth from these functions through the core's
//! route generator ([`super::source::Route`]).
//!
//! Both are a pure function of (duration, seed): the seed moves the
//! intermediate waypoints sideways (stream [`Stream::Route`]), the duration
//! scales the distance covered. A shortened Wuhan–Kaifeng run drives the same
//! fraction of the way north as the full 133-h run, with the same share of
//! time at rest, so short and full runs see the same kind of motion.

use super::source::{RouteConfig, Stop, Swing, SwingAxis};
use crate::error::{Error, Result};
use crate::rng::{Rng, Stream};

/// Start and end of the field test (paper §5), `[latitude, longitude]` deg.
pub const WUHAN_DEG: [f64; 2] = [30.3947, 114.3494];
pub const KAIFENG_DEG: [f64; 2] = [34.7920, 114.3680];
/// Length of the field test (h).
pub const WUHAN_KAIFENG_H: f64 = 133.0;
/// Height of the land route (m): the plain between Wuhan and Kaifeng.
pub const WUHAN_KAIFENG_HEIGHT_M: f64 = 25.0;
/// Intermediate waypoints of the land route; each is a stop (town, night).
const LAND_LEGS: usize = 12;
/// 1σ sideways offset of the land waypoints (m) at full length.
const LAND_JITTER_M: f64 = 6000.0;

/// Start of the ship run, `[latitude, longitude]` deg (East China Sea).
pub const SHIP_START_DEG: [f64; 2] = [30.0, 124.0];
/// Default length of the ship run (h).
pub const SHIP_H: f64 = 72.0;
/// Ship cruise speed (m/s, ≈ 14 kn).
const SHIP_SPEED_MPS: f64 = 7.2;
/// Length of one ship leg (m).
const SHIP_LEG_M: f64 = 60_000.0;

fn check_duration(field: &str, duration_h: f64) -> Result<()> {
    if duration_h.is_finite() && duration_h > 0.0 && duration_h <= 10_000.0 {
        Ok(())
    } else {
        Err(Error::config(
            field,
            format!("must be in (0, 10000] h, got {duration_h}"),
        ))
    }
}

/// The Wuhan–Kaifeng land vehicle over `duration_h` hours: a fraction
/// `min(1, duration_h / 133)` of the way from Wuhan to Kaifeng through
/// [`LAND_LEGS`] seeded waypoints, 60 km/h cruise, gentle road grade,
/// speed-gated roll/pitch swings, an initial stop and the rest of the time
/// spread evenly over stops at the waypoints; it arrives at `duration_h`.
pub fn wuhan_kaifeng(duration_h: f64, seed: u64) -> Result<RouteConfig> {
    check_duration("truth.duration_h", duration_h)?;
    let frac = (duration_h / WUHAN_KAIFENG_H).min(1.0);
    let end = [
        WUHAN_DEG[0] + frac * (KAIFENG_DEG[0] - WUHAN_DEG[0]),
        WUHAN_DEG[1] + frac * (KAIFENG_DEG[1] - WUHAN_DEG[1]),
    ];
    let mut rng = Rng::new(seed, Stream::Route);
    let lon_m = 111_000.0 * (WUHAN_DEG[0].to_radians()).cos();
    let mut waypoints = Vec::with_capacity(LAND_LEGS + 1);
    for i in 1..LAND_LEGS {
        let f = i as f64 / LAND_LEGS as f64;
        let side_m = LAND_JITTER_M * frac * rng.normal();
        waypoints.push([
            WUHAN_DEG[0] + f * (end[0] - WUHAN_DEG[0]),
            WUHAN_DEG[1] + f * (end[1] - WUHAN_DEG[1]) + side_m / lon_m,
        ]);
    }
    waypoints.push(end);
    let mut cfg = RouteConfig {
        start_deg: WUHAN_DEG,
        waypoints_deg: waypoints,
        height_m: WUHAN_KAIFENG_HEIGHT_M,
        cruise_speed_mps: 60.0 / 3.6,
        accel_mps2: 0.8,
        lateral_accel_mps2: 1.5,
        initial_stop_s: 0.0,
        stops: Vec::new(),
        grade_amplitude_m: 8.0,
        grade_wavelength_m: 4000.0,
        swings: vec![
            Swing {
                axis: SwingAxis::Roll,
                amplitude: 0.4,
                period_s: 3.1,
                phase_deg: 0.0,
            },
            Swing {
                axis: SwingAxis::Pitch,
                amplitude: 0.25,
                period_s: 2.3,
                phase_deg: 40.0,
            },
        ],
        swings_scale_with_speed: true,
    };
    // Driving time with the vehicle halting at every waypoint (each halt
    // splits a drive into two ramps), before any time at rest is added.
    let halts = |dwell_s: f64| -> Vec<Stop> {
        (0..LAND_LEGS - 1)
            .map(|w| Stop {
                waypoint: w,
                duration_s: dwell_s,
            })
            .collect()
    };
    cfg.stops = halts(0.0);
    let driving_s = super::source::Route::new(&cfg)?.duration_s();
    let rest_s = duration_h * 3600.0 - driving_s;
    if rest_s < 0.0 {
        return Err(Error::config(
            "truth.duration_h",
            format!("{duration_h} h is shorter than the driving time {driving_s:.0} s"),
        ));
    }
    // 5 % of the rest before moving off (alignment), the rest at the stops.
    cfg.initial_stop_s = 0.05 * rest_s;
    cfg.stops = halts(0.95 * rest_s / (LAND_LEGS - 1) as f64);
    Ok(cfg)
}

/// The ship over `duration_h` hours: legs of 60 km with seeded course changes
/// around north-east from [`SHIP_START_DEG`], ≈ 14 kn, wave-induced roll,
/// pitch and heave at sea (not gated by speed); still under way at `duration_h`.
pub fn ship(duration_h: f64, seed: u64) -> Result<RouteConfig> {
    check_duration("truth.duration_h", duration_h)?;
    let mut rng = Rng::new(seed, Stream::Route);
    let need_m = SHIP_SPEED_MPS * duration_h * 3600.0 * 1.05 + SHIP_LEG_M;
    let n = (need_m / SHIP_LEG_M).ceil() as usize;
    let (mut lat, mut lon) = (SHIP_START_DEG[0], SHIP_START_DEG[1]);
    let mut course_deg: f64 = 45.0;
    let mut waypoints = Vec::with_capacity(n);
    for _ in 0..n {
        // Course wanders around north-east and turns back toward the start
        // box (28–32 N, 122–127 E) when it leaves it.
        course_deg += 35.0 * rng.normal();
        let (s, c) = course_deg.to_radians().sin_cos();
        let mut nlat = lat + SHIP_LEG_M * c / 111_000.0;
        let mut nlon = lon + SHIP_LEG_M * s / (111_000.0 * lat.to_radians().cos());
        if !(28.0..=32.0).contains(&nlat) || !(122.0..=127.0).contains(&nlon) {
            course_deg += 180.0;
            let (s, c) = course_deg.to_radians().sin_cos();
            nlat = lat + SHIP_LEG_M * c / 111_000.0;
            nlon = lon + SHIP_LEG_M * s / (111_000.0 * lat.to_radians().cos());
        }
        lat = nlat;
        lon = nlon;
        waypoints.push([lat, lon]);
    }
    Ok(RouteConfig {
        start_deg: SHIP_START_DEG,
        waypoints_deg: waypoints,
        height_m: 0.0,
        cruise_speed_mps: SHIP_SPEED_MPS,
        accel_mps2: 0.05,
        lateral_accel_mps2: 0.1,
        initial_stop_s: 0.0,
        stops: Vec::new(),
        grade_amplitude_m: 0.0,
        grade_wavelength_m: 5000.0,
        swings: vec![
            Swing {
                axis: SwingAxis::Roll,
                amplitude: 3.0,
                period_s: 9.5,
                phase_deg: 0.0,
            },
            Swing {
                axis: SwingAxis::Roll,
                amplitude: 1.0,
                period_s: 13.7,
                phase_deg: 70.0,
            },
            Swing {
                axis: SwingAxis::Pitch,
                amplitude: 1.2,
                period_s: 6.8,
                phase_deg: 20.0,
            },
            Swing {
                axis: SwingAxis::Heave,
                amplitude: 0.6,
                period_s: 7.9,
                phase_deg: 110.0,
            },
        ],
        swings_scale_with_speed: false,
    })
}

#[cfg(test)]
mod tests {
    use super::super::source::Route;
    use super::*;

    #[test]
    fn land_route_arrives_at_kaifeng_at_the_end_of_the_full_run() {
        let r = Route::new(&wuhan_kaifeng(WUHAN_KAIFENG_H, 1).unwrap()).unwrap();
        assert!((r.duration_s() - WUHAN_KAIFENG_H * 3600.0).abs() < 1e-3);
        let end = r.sample(WUHAN_KAIFENG_H * 3600.0 + 1.0);
        assert!((end.lat_rad.to_degrees() - KAIFENG_DEG[0]).abs() < 1e-9);
        assert!((end.lon_rad.to_degrees() - KAIFENG_DEG[1]).abs() < 1e-9);
        let start = r.sample(0.0);
        assert!((start.lat_rad.to_degrees() - WUHAN_DEG[0]).abs() < 1e-12);
        assert!(
            r.length_m() > 480e3 && r.length_m() < 560e3,
            "{}",
            r.length_m()
        );
    }

    #[test]
    fn shortened_land_route_scales_and_seed_replays() {
        let a = wuhan_kaifeng(2.0, 7).unwrap();
        let b = wuhan_kaifeng(2.0, 7).unwrap();
        let c = wuhan_kaifeng(2.0, 8).unwrap();
        assert_eq!(a.waypoints_deg, b.waypoints_deg);
        assert_ne!(a.waypoints_deg, c.waypoints_deg);
        let r = Route::new(&a).unwrap();
        assert!((r.duration_s() - 7200.0).abs() < 1e-3);
        assert!(
            r.length_m() > 5e3 && r.length_m() < 12e3,
            "{}",
            r.length_m()
        );
        assert!(wuhan_kaifeng(0.0, 1).is_err());
        assert!(wuhan_kaifeng(f64::NAN, 1)
            .unwrap_err()
            .to_string()
            .contains("truth.duration_h"));
    }

    #[test]
    fn scenario_files_name_the_routes() {
        use super::super::source::{TruthSource, TruthSourceConfig};
        let cfg: TruthSourceConfig =
            toml::from_str("kind = \"wuhan_kaifeng\"\nduration_h = 2.0\nseed = 3").unwrap();
        let src = TruthSource::new(&cfg).unwrap();
        let direct = Route::new(&wuhan_kaifeng(2.0, 3).unwrap()).unwrap();
        assert_eq!(src.sample(1800.0).lat_rad, direct.sample(1800.0).lat_rad);
        let cfg: TruthSourceConfig = toml::from_str("kind = \"ship\"").unwrap();
        assert!(matches!(
            cfg,
            TruthSourceConfig::Ship {
                duration_h: SHIP_H,
                seed: 1
            }
        ));
        assert!(toml::from_str::<TruthSourceConfig>("kind = \"ship\"\nspeed = 3").is_err());
    }

    #[test]
    fn ship_is_under_way_for_the_whole_run_and_stays_at_sea() {
        let cfg = ship(SHIP_H, 1).unwrap();
        let r = Route::new(&cfg).unwrap();
        assert!(r.duration_s() > SHIP_H * 3600.0);
        for w in &cfg.waypoints_deg {
            assert!(
                (27.0..=33.0).contains(&w[0]) && (121.0..=128.0).contains(&w[1]),
                "{w:?}"
            );
        }
        let s = r.sample(10.0 * 3600.0);
        let speed = s.v_eb_n[0].hypot(s.v_eb_n[1]);
        assert!(speed > 1.0, "{speed}");
    }
}
