//! The resets as linear maps (module docs, "Resets as linear maps"): what a
//! fix does is the method's [`FixRule`]; the TPR window is
//! [`crate::reset`]'s own, with memory states and rows of the map as what it
//! holds and does.

use super::analysis::Analysis;
use super::{DR, PSI};
use crate::earth::EarthAt;
use crate::error::{Error, Result};
use crate::reset::window::{Window, WindowHost};
use crate::reset::{FixRule, Kalman, Meas, ResetContext, ResetSi, WindowSpec};
use nalgebra::{DMatrix, DVector};

/// Where the reset method keeps what it remembers.
#[derive(Debug, Clone)]
pub(super) enum MethodState {
    Ignore,
    Position,
    /// TPR family: the window (its fixes hold the memory states of their δL,
    /// δλ), its length, the memory states (δL, δλ) of the fixes before the
    /// last, and that of δL just before the anchor's reset.
    Window {
        window: Window<usize>,
        spec: WindowSpec,
        len: usize,
        slots: Vec<[usize; 2]>,
        before: usize,
    },
    /// Kalman: the filter (its P; x̂ lives in the slots), the slots of x̂ and
    /// the fixes so far.
    Kalman {
        filter: Box<Kalman>,
        slots: [usize; 3],
        fixes: u32,
    },
}

impl MethodState {
    /// The memory of `cfg`'s method in the states from `m` on, and the state
    /// dimension with it.
    pub(super) fn new(cfg: &ResetSi, m: usize) -> (Self, usize) {
        match cfg.method.spec().rule {
            FixRule::Ignore => (MethodState::Ignore, m),
            FixRule::Position => (MethodState::Position, m),
            FixRule::Window(spec) => {
                let len = spec.len(cfg.ls_fixes);
                let slots = (0..len - 1).map(|i| [m + 2 * i, m + 2 * i + 1]).collect();
                let before = m + 2 * (len - 1);
                let window = Window::default();
                let state = MethodState::Window {
                    window,
                    spec,
                    len,
                    slots,
                    before,
                };
                (state, before + 1)
            }
            FixRule::Kalman => {
                let state = MethodState::Kalman {
                    filter: Box::new(Kalman::new(&cfg.kalman)),
                    slots: [m, m + 1, m + 2],
                    fixes: 0,
                };
                (state, m + 3)
            }
        }
    }
}

/// The map of one fix on the extended vector y = [z; n_N; n_E] (n the fix
/// noise), composed op by op: M ← op · M.
struct FixMap {
    map: DMatrix<f64>,
    /// Rows of the measured δL, δλ (INS − fix) on y.
    rl: DVector<f64>,
    rn: DVector<f64>,
    /// δθ^n per metre of δE and δN.
    d: [[f64; 3]; 2],
    n_n: usize,
    n_e: usize,
}

impl FixMap {
    fn new(m: usize, e: &EarthAt) -> Self {
        let me = m + 2;
        let (n_n, n_e) = (m, m + 1);
        let mut rl = DVector::<f64>::zeros(me);
        let mut rn = DVector::<f64>::zeros(me);
        rl[DR + 1] = e.inv_rm_h;
        rl[n_n] = -e.inv_rm_h;
        rn[DR] = e.inv_rn_h_cos;
        rn[n_e] = -e.inv_rn_h_cos;
        FixMap {
            map: DMatrix::identity(me, me),
            rl,
            rn,
            d: Analysis::dtheta_of_dr(e),
            n_n,
            n_e,
        }
    }

    fn identity(&self) -> DMatrix<f64> {
        DMatrix::identity(self.map.nrows(), self.map.nrows())
    }

    fn unit(&self, i: usize) -> DVector<f64> {
        let mut v = DVector::<f64>::zeros(self.map.nrows());
        v[i] = 1.0;
        v
    }

    fn then(&mut self, op: DMatrix<f64>) {
        self.map = op * &self.map;
    }

    /// States `rows` := the given rows of y.
    fn set_rows(&mut self, rows: &[(usize, DVector<f64>)]) {
        let mut op = self.identity();
        for (i, r) in rows {
            op.set_row(*i, &r.transpose());
        }
        self.then(op);
    }

    /// ψ += δθ(δr_h) − δθ(n); δr_h := n.
    fn reset_position(&mut self) {
        let (d, n_n, n_e) = (self.d, self.n_n, self.n_e);
        let mut op = self.identity();
        for i in 0..3 {
            op[(PSI + i, DR)] += d[0][i];
            op[(PSI + i, DR + 1)] += d[1][i];
            op[(PSI + i, n_e)] -= d[0][i];
            op[(PSI + i, n_n)] -= d[1][i];
        }
        for (r, n) in [(DR, n_e), (DR + 1, n_n)] {
            op.row_mut(r).fill(0.0);
            op[(r, n)] = 1.0;
        }
        self.then(op);
    }

    /// φ⁺ = φ⁻ − φ̂_U e_U (ψ_U −= φ̂_U) with φ̂_U = g·y, into `op`.
    fn correct_azimuth(op: &mut DMatrix<f64>, g: &DVector<f64>) {
        let r = op.row(PSI + 2) - g.transpose();
        op.set_row(PSI + 2, &r);
    }
}

/// The window's host: the map, and where the window's fixes are held.
struct WindowMap<'a> {
    fm: &'a mut FixMap,
    slots: &'a [[usize; 2]],
    before: usize,
    ctx: &'a ResetContext,
}

impl WindowHost for WindowMap<'_> {
    type Held = usize;
    type Applied = ();

    fn hold(&mut self, k: usize) -> [usize; 2] {
        let s = self.slots[k];
        let rows = [(s[0], self.fm.rl.clone()), (s[1], self.fm.rn.clone())];
        self.fm.set_rows(&rows);
        s
    }

    fn hold_dlat_before(&mut self) -> usize {
        self.fm.set_rows(&[(self.before, self.fm.rl.clone())]);
        self.before
    }

    fn reset_position(&mut self) {
        self.fm.reset_position();
    }

    fn correct_azimuth(
        &mut self,
        spec: &WindowSpec,
        held: &[Meas<usize>],
        dlat_before: usize,
        t_s: f64,
        lat_rad: f64,
    ) {
        // Inputs: (δL, δλ) of each held fix, of this fix (live rows), then δL
        // before the anchor's reset.
        let mut inputs: Vec<DVector<f64>> = Vec::new();
        for h in held {
            inputs.push(self.fm.unit(h.dlat_rad));
            inputs.push(self.fm.unit(h.dlon_rad));
        }
        inputs.push(self.fm.rl.clone());
        inputs.push(self.fm.rn.clone());
        inputs.push(self.fm.unit(dlat_before));
        let fixes: Vec<(f64, f64)> = held
            .iter()
            .map(|h| (h.t_s, h.lat_rad))
            .chain([(t_s, lat_rad)])
            .collect();
        let c = spec.coefficients(&fixes, self.ctx);
        let mut g = DVector::<f64>::zeros(self.fm.map.nrows());
        for (row, c) in inputs.iter().zip(&c) {
            g += row * *c;
        }
        let mut op = self.fm.identity();
        FixMap::correct_azimuth(&mut op, &g);
        self.fm.then(op);
    }

    fn forget(&mut self, held: &[Meas<usize>], dlat_before: usize) {
        let mut op = self.fm.identity();
        for h in held {
            op.row_mut(h.dlat_rad).fill(0.0);
            op.row_mut(h.dlon_rad).fill(0.0);
        }
        op.row_mut(dlat_before).fill(0.0);
        self.fm.then(op);
    }
}

impl Analysis {
    /// Applies the reset method's linear map at a fix at `t_s`.
    pub(super) fn fix(&mut self, t_s: f64) -> Result<()> {
        let e = self.frame(t_s).earth;
        let lat = self.source.sample(t_s).lat_rad;
        let m = self.m;
        let mut fm = FixMap::new(m, &e);
        let ctx = self.ctx;
        match &mut self.method_state {
            MethodState::Ignore => {}
            MethodState::Position => fm.reset_position(),
            MethodState::Window {
                window,
                spec,
                len,
                slots,
                before,
            } => {
                let mut host = WindowMap {
                    fm: &mut fm,
                    slots,
                    before: *before,
                    ctx: &ctx,
                };
                // The fix times are validated, but the window checks each Δ
                // as the simulator's does: its error is the schedule's.
                window
                    .fix(*len, spec, &mut host, t_s, lat)
                    .map_err(|e| match e {
                        Error::InvalidInput { reason, .. } => Error::input(
                            "reset.fix_times_h",
                            format!("scheduled fix at t = {t_s} s: {reason}"),
                        ),
                        e => e,
                    })?;
            }
            MethodState::Kalman {
                filter,
                slots,
                fixes,
            } => {
                let lin = filter.linear_fix(&ctx, *fixes, t_s, lat);
                *fixes += 1;
                let inputs = [
                    fm.unit(slots[0]),
                    fm.unit(slots[1]),
                    fm.unit(slots[2]),
                    fm.rl.clone(),
                    fm.rn.clone(),
                ];
                let me = m + 2;
                let mut g = DVector::<f64>::zeros(me);
                let mut x_rows = [
                    DVector::<f64>::zeros(me),
                    DVector::<f64>::zeros(me),
                    DVector::<f64>::zeros(me),
                ];
                for (j, row) in inputs.iter().enumerate() {
                    g += row * lin.phi_u[j];
                    for (i, xr) in x_rows.iter_mut().enumerate() {
                        *xr += row * lin.x[j][i];
                    }
                }
                let mut op = fm.identity();
                FixMap::correct_azimuth(&mut op, &g);
                for (i, xr) in x_rows.iter().enumerate() {
                    op.set_row(slots[i], &xr.transpose());
                }
                fm.then(op);
                fm.reset_position();
            }
        }
        self.apply_fix_map(fm.map)
    }

    /// Applies T = the first m rows of a fix's map: μ ← Tμ, Γ ← TΓ,
    /// P ← T blkdiag(P, σ²I) Tᵀ.
    fn apply_fix_map(&mut self, map: DMatrix<f64>) -> Result<()> {
        let m = self.m;
        let (n_n, n_e) = (m, m + 1);
        let t = map.rows(0, m).into_owned();
        let sig = self.si.reset.fix_noise_m;
        let mut pe = DMatrix::<f64>::zeros(m + 2, m + 2);
        pe.view_mut((0, 0), (m, m)).copy_from(&self.p);
        pe[(n_n, n_n)] = sig * sig;
        pe[(n_e, n_e)] = sig * sig;
        self.p = &t * pe * t.transpose();
        let tz = t.columns(0, m).into_owned();
        self.mean = &tz * &self.mean;
        self.gamma = &tz * &self.gamma;
        if !self.mean.iter().all(|x| x.is_finite()) {
            return Err(Error::NonFinite {
                what: "covariance mean after a fix".into(),
                at_tick: 0,
            });
        }
        Ok(())
    }
}
