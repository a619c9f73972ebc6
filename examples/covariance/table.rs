//! The validation table of `drins covariance` against Monte Carlo: sample
//! statistics, the two CSV files (Monte Carlo statistics, covariance rows at
//! the checkpoints) and the Markdown table made from them, for the
//! validation example (examples/covariance/main.rs; the §4.3 comparison,
//! examples/stationary_tpr/covariance_check.rs, uses its `stat`);
//! tests/covariance_validation.rs checks the README against the table it
//! wrote.

use std::fmt::Write as _;

/// Sample statistics of one channel at one time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stat {
    pub mean: f64,
    pub sigma: f64,
    /// Standard error of `sigma`, from the sample's own fourth moment:
    /// SE(s)/s = √((m₄/s⁴ − 1)/(4N)) (≈ 1/√(2N) when Gaussian).
    pub sigma_se: f64,
}

pub fn stat(v: &[f64]) -> Stat {
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    let m2 = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n;
    let m4 = v.iter().map(|x| (x - mean).powi(4)).sum::<f64>() / n;
    let sigma = (m2 * n / (n - 1.0)).sqrt();
    let rel = ((m4 / (m2 * m2) - 1.0).max(0.0) / (4.0 * n)).sqrt();
    Stat {
        mean,
        sigma,
        sigma_se: rel * sigma,
    }
}

/// The recorded channels, in the order of [`McRow::st`] and [`CovPoint::sigma`].
pub const CHANNELS: [&str; 5] = [
    "phi_east_arcmin",
    "phi_north_arcmin",
    "phi_up_arcmin",
    "north_m",
    "east_m",
];
/// The checkpoints after t₂ (h).
pub const AFTER_T2_H: [f64; 3] = [6.0, 27.0, 51.0];
/// The tolerance: 10 % or 3 standard errors of the Monte Carlo σ, whichever is larger.
pub const REL_TOL: f64 = 0.10;
pub const SE_TOL: f64 = 3.0;

/// The checkpoint times of a case with its second fix at `t2_h`: t₂, then t₂ + each of [`AFTER_T2_H`].
pub fn checkpoints(t2_h: f64) -> [f64; 4] {
    [
        t2_h,
        t2_h + AFTER_T2_H[0],
        t2_h + AFTER_T2_H[1],
        t2_h + AFTER_T2_H[2],
    ]
}

/// Monte Carlo statistics of one case and method at one time.
#[derive(Debug, Clone, PartialEq)]
pub struct McRow {
    pub case: String,
    pub method: String,
    pub t2_h: f64,
    pub time_h: f64,
    pub runs: usize,
    pub st: [Stat; 5],
}

/// The covariance σ of one case and method at one time (None: not followed).
#[derive(Debug, Clone, PartialEq)]
pub struct CovPoint {
    pub case: String,
    pub method: String,
    pub time_h: f64,
    pub sigma: Option<[f64; 5]>,
}

fn field(rec: &csv::StringRecord, i: usize, path: &str) -> Result<f64, String> {
    rec[i]
        .parse::<f64>()
        .map_err(|e| format!("{path}: field {i} {:?}: {e}", &rec[i]))
}

pub fn write_mc(path: &str, rows: &[McRow]) -> Result<(), String> {
    let mut w = csv::Writer::from_path(path).map_err(|e| format!("cannot write {path}: {e}"))?;
    let mut header: Vec<String> = ["case", "method", "t2_h", "time_h", "runs"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    for c in CHANNELS {
        header.extend([
            format!("mean_{c}"),
            format!("sigma_{c}"),
            format!("sigma_se_{c}"),
        ]);
    }
    w.write_record(&header).map_err(|e| e.to_string())?;
    for r in rows {
        let mut rec = vec![
            r.case.clone(),
            r.method.clone(),
            format!("{}", r.t2_h),
            format!("{}", r.time_h),
            r.runs.to_string(),
        ];
        for s in &r.st {
            rec.extend([
                format!("{:.9e}", s.mean),
                format!("{:.9e}", s.sigma),
                format!("{:.9e}", s.sigma_se),
            ]);
        }
        w.write_record(&rec).map_err(|e| e.to_string())?;
    }
    w.flush().map_err(|e| e.to_string())
}

pub fn read_mc(path: &str) -> Result<Vec<McRow>, String> {
    let mut r = csv::Reader::from_path(path).map_err(|e| format!("cannot read {path}: {e}"))?;
    let mut out = Vec::new();
    for rec in r.records() {
        let rec = rec.map_err(|e| format!("{path}: {e}"))?;
        let mut st = [Stat {
            mean: 0.0,
            sigma: 0.0,
            sigma_se: 0.0,
        }; 5];
        for (c, s) in st.iter_mut().enumerate() {
            *s = Stat {
                mean: field(&rec, 5 + 3 * c, path)?,
                sigma: field(&rec, 6 + 3 * c, path)?,
                sigma_se: field(&rec, 7 + 3 * c, path)?,
            };
        }
        out.push(McRow {
            case: rec[0].to_string(),
            method: rec[1].to_string(),
            t2_h: field(&rec, 2, path)?,
            time_h: field(&rec, 3, path)?,
            runs: rec[4].parse().map_err(|e| format!("{path}: runs: {e}"))?,
            st,
        });
    }
    Ok(out)
}

pub fn write_cov(path: &str, rows: &[CovPoint]) -> Result<(), String> {
    let mut w = csv::Writer::from_path(path).map_err(|e| format!("cannot write {path}: {e}"))?;
    let mut header: Vec<String> = ["case", "method", "time_h"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    header.extend(CHANNELS.iter().map(|c| format!("sigma_{c}")));
    w.write_record(&header).map_err(|e| e.to_string())?;
    for r in rows {
        let mut rec = vec![r.case.clone(), r.method.clone(), format!("{}", r.time_h)];
        match r.sigma {
            Some(s) => rec.extend(s.iter().map(|x| format!("{x:.9e}"))),
            None => rec.extend(std::iter::repeat_n(String::new(), 5)),
        }
        w.write_record(&rec).map_err(|e| e.to_string())?;
    }
    w.flush().map_err(|e| e.to_string())
}

/// The comparison table (Markdown) of every case and method of `mc`, in
/// their order there, and the number of comparisons outside the tolerance.
pub fn table(mc: &[McRow], cov: &[CovPoint]) -> Result<(String, usize), String> {
    let mut md = String::new();
    let _ = writeln!(
        md,
        "| case | method | quantity | covariance σ | Monte Carlo σ ± SE (runs) | cov/MC − 1 | tolerance | within |"
    );
    let _ = writeln!(md, "|---|---|---|---:|---:|---:|---:|---|");
    let mut outside = 0;
    let mut seen: Vec<(&str, &str)> = Vec::new();
    for m in mc {
        if seen.contains(&(m.case.as_str(), m.method.as_str())) {
            continue;
        }
        seen.push((&m.case, &m.method));
        let times = checkpoints(m.t2_h);
        for (k, t_h) in times.iter().enumerate() {
            let channels: &[(usize, &str)] = if k == 0 {
                &[(2, "φ_U just after t₂ (′)")]
            } else {
                &[(3, "north"), (4, "east")]
            };
            let mrow = mc
                .iter()
                .find(|r| r.case == m.case && r.method == m.method && (r.time_h - t_h).abs() < 1e-6)
                .ok_or(format!(
                    "no Monte Carlo row of {} {} at {t_h} h",
                    m.case, m.method
                ))?;
            let crow = cov
                .iter()
                .find(|r| r.case == m.case && r.method == m.method && (r.time_h - t_h).abs() < 1e-6)
                .ok_or(format!(
                    "no covariance row of {} {} at {t_h} h",
                    m.case, m.method
                ))?;
            for &(ch, name) in channels {
                let label = if k == 0 {
                    name.to_string()
                } else {
                    format!("{name} at t₂ + {} h (m)", AFTER_T2_H[k - 1])
                };
                let s = mrow.st[ch];
                let tol = REL_TOL.max(SE_TOL * s.sigma_se / s.sigma);
                let mc_text = format!("{:.4} ± {:.4} ({})", s.sigma, s.sigma_se, mrow.runs);
                match crow.sigma {
                    Some(c) => {
                        let rel = c[ch] / s.sigma - 1.0;
                        let ok = rel.abs() <= tol;
                        outside += usize::from(!ok);
                        let _ = writeln!(
                            md,
                            "| {} | {} | {label} | {:.4} | {mc_text} | {:+.1} % | ±{:.1} % | {} |",
                            m.case,
                            m.method,
                            c[ch],
                            100.0 * rel,
                            100.0 * tol,
                            if ok { "yes" } else { "**no**" }
                        );
                    }
                    None => {
                        let _ = writeln!(
                            md,
                            "| {} | {} | {label} | not followed | {mc_text} | — | — | — |",
                            m.case, m.method
                        );
                    }
                }
            }
        }
    }
    Ok((md, outside))
}
