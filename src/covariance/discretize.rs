//! Φ, Ψ and Q_d of a step with F held (module docs, "Discretization"), and
//! their cache for a vehicle at rest.

use super::M9;

/// Largest step of the Taylor series before doubling (s), and its order.
const TAYLOR_STEP_S: f64 = 0.25;
const TAYLOR_ORDER: usize = 14;

/// Φ, Ψ, Q_d of one step (module docs, "Discretization").
#[derive(Debug, Clone)]
pub(super) struct Disc {
    pub(super) phi: M9,
    pub(super) psi: M9,
    pub(super) q: M9,
}

fn discretize(f: &M9, qc: &M9, h: f64) -> Disc {
    let mut k = 0;
    let mut tau = h;
    while tau > TAYLOR_STEP_S {
        tau *= 0.5;
        k += 1;
    }
    let ft = f * tau;
    let mut term = M9::identity();
    let mut phi = M9::identity();
    let mut psi = M9::identity();
    for n in 1..=TAYLOR_ORDER {
        term = term * ft / n as f64;
        phi += term;
        psi += term / (n + 1) as f64;
    }
    psi *= tau;
    let mut y = qc * tau;
    let mut q = y;
    for n in 1..TAYLOR_ORDER {
        y = (f * y + y * f.transpose()) * (tau / (n + 1) as f64);
        q += y;
    }
    for _ in 0..k {
        q += phi * q * phi.transpose();
        psi += phi * psi;
        phi *= phi;
    }
    Disc { phi, psi, q }
}

/// A cache of [`Disc`] by step length for one F (the vehicle at rest).
#[derive(Debug, Default)]
pub(super) struct DiscCache {
    f: Option<M9>,
    entries: Vec<(u64, Disc)>,
}

impl DiscCache {
    pub(super) fn get(&mut self, f: &M9, qc: &M9, h: f64) -> Disc {
        if self.f.as_ref() != Some(f) {
            self.f = Some(*f);
            self.entries.clear();
        }
        let key = h.to_bits();
        if let Some((_, d)) = self.entries.iter().find(|(k, _)| *k == key) {
            return d.clone();
        }
        let d = discretize(f, qc, h);
        if self.entries.len() >= 64 {
            self.entries.remove(0);
        }
        self.entries.push((key, d.clone()));
        d
    }
}
