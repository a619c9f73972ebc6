//! The covariance analysis through the C API (`drins_covariance`): the core's
//! `drins::covariance` (mean and 1σ of the errors of a scenario for any reset
//! methods, no Monte Carlo), its rows, its CSV and its notes. Failures go to
//! the calling thread's last error (`drins_sim_last_error(NULL)`).

use super::{drins_status, guard, parse_scenario, to_cstring, Fail};
use drins_core::covariance::{self, CovRow};
use drins_core::reset::ResetMethod;
use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// The result of `drins_covariance` (opaque): the rows of each method, the
/// CSV of `drins covariance` and the model's notes. Release with
/// `drins_covariance_free`.
pub struct drins_cov_result {
    results: Vec<(ResetMethod, Vec<CovRow>)>,
    names: Vec<CString>,
    csv: CString,
    notes: CString,
}

/// One row of the analysis: mean and 1σ of each error (datasheet units).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct drins_cov_row {
    /// Time since the start (h).
    pub time_h: f64,
    /// Nonzero where the linear model follows the simulator; 0 where it does
    /// not (then every field below is NaN; `drins_covariance_notes` says why).
    pub followed: i32,
    /// Mean of φ east (arcmin).
    pub mean_phi_east_arcmin: f64,
    /// 1σ of φ east (arcmin).
    pub sigma_phi_east_arcmin: f64,
    /// Mean of φ north (arcmin).
    pub mean_phi_north_arcmin: f64,
    /// 1σ of φ north (arcmin).
    pub sigma_phi_north_arcmin: f64,
    /// Mean of φ up, the azimuth error (arcmin).
    pub mean_phi_up_arcmin: f64,
    /// 1σ of φ up (arcmin).
    pub sigma_phi_up_arcmin: f64,
    /// Mean north position error (m).
    pub mean_north_m: f64,
    /// 1σ of the north position error (m).
    pub sigma_north_m: f64,
    /// Mean east position error (m).
    pub mean_east_m: f64,
    /// 1σ of the east position error (m).
    pub sigma_east_m: f64,
    /// √(σ_N² + σ_E²): the rms radial scatter about the mean (m).
    pub sigma_radial_m: f64,
    /// √(μ_N² + μ_E² + σ_N² + σ_E²): the rms radial error (m).
    pub rms_radial_m: f64,
}

impl From<&CovRow> for drins_cov_row {
    fn from(r: &CovRow) -> Self {
        drins_cov_row {
            time_h: r.time_h,
            followed: i32::from(r.followed),
            mean_phi_east_arcmin: r.mean_phi_east_arcmin,
            sigma_phi_east_arcmin: r.sigma_phi_east_arcmin,
            mean_phi_north_arcmin: r.mean_phi_north_arcmin,
            sigma_phi_north_arcmin: r.sigma_phi_north_arcmin,
            mean_phi_up_arcmin: r.mean_phi_up_arcmin,
            sigma_phi_up_arcmin: r.sigma_phi_up_arcmin,
            mean_north_m: r.mean_north_m,
            sigma_north_m: r.sigma_north_m,
            mean_east_m: r.mean_east_m,
            sigma_east_m: r.sigma_east_m,
            sigma_radial_m: r.sigma_radial_m,
            rms_radial_m: r.rms_radial_m,
        }
    }
}

/// The methods of a comma-separated list (NULL or "": none).
///
/// # Safety
/// `methods` is NULL or a NUL-terminated string.
unsafe fn parse_methods(methods: *const c_char) -> Result<Vec<ResetMethod>, Fail> {
    if methods.is_null() {
        return Ok(Vec::new());
    }
    // SAFETY: the caller guarantees a NUL-terminated string.
    let text = unsafe { CStr::from_ptr(methods) }.to_str().map_err(|e| {
        Fail::new(
            drins_status::DRINS_INVALID_ARGUMENT,
            format!("invalid argument `methods`: not UTF-8 ({e})"),
        )
    })?;
    text.split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|name| {
            ResetMethod::ALL
                .into_iter()
                .find(|m| m.name() == name)
                .ok_or_else(|| {
                    let known: Vec<&str> = ResetMethod::ALL.iter().map(|m| m.name()).collect();
                    Fail::new(
                        drins_status::DRINS_INVALID_ARGUMENT,
                        format!(
                            "invalid argument `methods`: unknown method {name:?} (known: {})",
                            known.join(", ")
                        ),
                    )
                })
        })
        .collect()
}

/// Runs the covariance analysis of a scenario (`drins covariance`; the same
/// JSON schema as `drins_sim_new`, NULL = every default) for the reset
/// methods in `methods` (comma-separated names, e.g. "conventional,tpr";
/// NULL or "" = the scenario's `sim.reset.method`): the mean and 1σ of φ and
/// of the north/east error at t = 0, every `run.output_interval_s` and at the
/// end, in one linear propagation (no Monte Carlo).
///
/// On success `*out` receives a new result (free it with
/// `drins_covariance_free`). Errors: `DRINS_NULL_POINTER` (out),
/// `DRINS_INVALID_CONFIG` (the scenario), `DRINS_INVALID_ARGUMENT` (an
/// unknown method, a fix schedule the method rejects); the message is
/// `drins_sim_last_error(NULL)` on the calling thread.
///
/// # Safety
/// `json` and `methods` are NULL or NUL-terminated UTF-8 strings; `out` is writable.
#[no_mangle]
pub unsafe extern "C" fn drins_covariance(
    json: *const c_char,
    methods: *const c_char,
    out: *mut *mut drins_cov_result,
) -> drins_status {
    guard(|| {
        if out.is_null() {
            return Err(Fail::null("out"));
        }
        // SAFETY: forwarded caller guarantees.
        let scenario = unsafe { parse_scenario(json) }?;
        let methods = unsafe { parse_methods(methods) }?;
        let notes = covariance::notes(&scenario)?;
        let results = covariance::analyse(&scenario, &methods)?;
        let mut csv = Vec::new();
        covariance::write_csv(&mut csv, &results, &notes).map_err(|e| {
            Fail::new(
                drins_status::DRINS_INVALID_CONFIG,
                format!("writing the covariance CSV: {e}"),
            )
        })?;
        let mut lines = vec![format!("model: {}", notes.vertical)];
        lines.extend(notes.limits.iter().map(|l| format!("limit: {l}")));
        let names = results.iter().map(|(m, _)| to_cstring(m.name())).collect();
        let h = Box::new(drins_cov_result {
            results,
            names,
            csv: to_cstring(&String::from_utf8_lossy(&csv)),
            notes: to_cstring(&lines.join("\n")),
        });
        // SAFETY: checked non-NULL above; the caller guarantees it is writable.
        unsafe { *out = Box::into_raw(h) };
        Ok(())
    })
}

/// # Safety
/// `cov` is NULL or a live result.
unsafe fn result<'a>(cov: *const drins_cov_result) -> Result<&'a drins_cov_result, Fail> {
    // SAFETY: the caller guarantees `cov` is NULL or live.
    unsafe { cov.as_ref() }.ok_or_else(|| Fail::null("cov"))
}

/// The number of methods and of rows per method of a result (every method
/// has the same rows) into `*methods` and `*rows`.
///
/// Errors: `DRINS_NULL_POINTER`.
///
/// # Safety
/// `cov` is a live result; `methods` and `rows` are writable.
#[no_mangle]
pub unsafe extern "C" fn drins_covariance_size(
    cov: *const drins_cov_result,
    methods: *mut usize,
    rows: *mut usize,
) -> drins_status {
    guard(|| {
        // SAFETY: forwarded caller guarantees.
        let c = unsafe { result(cov) }?;
        if methods.is_null() || rows.is_null() {
            return Err(Fail::null(if methods.is_null() {
                "methods"
            } else {
                "rows"
            }));
        }
        // SAFETY: checked non-NULL; the caller guarantees writability.
        unsafe {
            *methods = c.results.len();
            *rows = c.results.first().map_or(0, |r| r.1.len());
        }
        Ok(())
    })
}

/// The name of method `index` of a result ("tpr", …), owned by the result;
/// NULL if `cov` is NULL or `index` is out of range. Do not free.
///
/// # Safety
/// `cov` is NULL or a live result.
#[no_mangle]
pub unsafe extern "C" fn drins_covariance_method(
    cov: *const drins_cov_result,
    index: usize,
) -> *const c_char {
    catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the caller guarantees `cov` is NULL or live.
        match unsafe { cov.as_ref() }.and_then(|c| c.names.get(index)) {
            Some(n) => n.as_ptr(),
            None => std::ptr::null(),
        }
    }))
    .unwrap_or(std::ptr::null())
}

/// Row `row` of method `method` into `*out`.
///
/// Errors: `DRINS_NULL_POINTER`, `DRINS_INVALID_ARGUMENT` (an index out of
/// range, naming it and the size).
///
/// # Safety
/// `cov` is a live result; `out` is writable.
#[no_mangle]
pub unsafe extern "C" fn drins_covariance_row(
    cov: *const drins_cov_result,
    method: usize,
    row: usize,
    out: *mut drins_cov_row,
) -> drins_status {
    guard(|| {
        // SAFETY: forwarded caller guarantees.
        let c = unsafe { result(cov) }?;
        if out.is_null() {
            return Err(Fail::null("out"));
        }
        let range = |what: &str, i: usize, n: usize| {
            Fail::new(
                drins_status::DRINS_INVALID_ARGUMENT,
                format!("invalid argument `{what}`: must be < {n}, got {i}"),
            )
        };
        let (_, rows) = c
            .results
            .get(method)
            .ok_or_else(|| range("method", method, c.results.len()))?;
        let r = rows.get(row).ok_or_else(|| range("row", row, rows.len()))?;
        // SAFETY: checked non-NULL; the caller guarantees writability.
        unsafe { *out = r.into() };
        Ok(())
    })
}

/// The result as the CSV of `drins covariance` (a `method` column, then the
/// row fields; `# ` lines first when the notes have something to say beyond
/// the defaults), owned by the result; "" if `cov` is NULL. Do not free.
///
/// # Safety
/// `cov` is NULL or a live result.
#[no_mangle]
pub unsafe extern "C" fn drins_covariance_csv(cov: *const drins_cov_result) -> *const c_char {
    static EMPTY: &CStr = c"";
    catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the caller guarantees `cov` is NULL or live.
        unsafe { cov.as_ref() }.map_or(EMPTY.as_ptr(), |c| c.csv.as_ptr())
    }))
    .unwrap_or(EMPTY.as_ptr())
}

/// What the model assumed and where it does not follow the simulator, one
/// line each: `model: ` the vertical channel it assumes, then `limit: ` each
/// limit (rows with `followed == 0`). Owned by the result; "" if `cov` is
/// NULL. Do not free.
///
/// # Safety
/// `cov` is NULL or a live result.
#[no_mangle]
pub unsafe extern "C" fn drins_covariance_notes(cov: *const drins_cov_result) -> *const c_char {
    static EMPTY: &CStr = c"";
    catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the caller guarantees `cov` is NULL or live.
        unsafe { cov.as_ref() }.map_or(EMPTY.as_ptr(), |c| c.notes.as_ptr())
    }))
    .unwrap_or(EMPTY.as_ptr())
}

/// Frees a result. NULL is allowed (no-op). Always returns `DRINS_OK`.
///
/// # Safety
/// `cov` is NULL or a live result, not used again after this call.
#[no_mangle]
pub unsafe extern "C" fn drins_covariance_free(cov: *mut drins_cov_result) -> drins_status {
    guard(|| {
        if !cov.is_null() {
            // SAFETY: the caller hands back ownership of a result made by Box::into_raw.
            drop(unsafe { Box::from_raw(cov) });
        }
        Ok(())
    })
}

#[cfg(test)]
#[path = "covariance_tests.rs"]
mod tests;
