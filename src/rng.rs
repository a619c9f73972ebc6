//! Randomness: one seeded, serializable generator per noise effect, so that a
//! run replays bit for bit and switching one effect on or off (gyro
//! Gauss-Markov noise, say, or fix noise) never shifts the realization of any
//! other (TPR and conventional runs with one seed see the very same gyro
//! noise). src/sim/noise_tests.rs checks this by toggling each effect.

use rand_core::{RngCore, SeedableRng};
use rand_distr::{Distribution, StandardNormal};
use rand_xoshiro::Xoshiro256PlusPlus;
use serde::{Deserialize, Serialize};

/// Independent random streams derived from the run seed.
#[derive(Debug, Clone, Copy)]
#[repr(u64)]
pub enum Stream {
    /// Constant error draws (biases, scale factors, misalignments,
    /// g-sensitivity), drawn in a fixed order whatever the σ values.
    Draws = 1,
    /// Gyro angle random walk (per-tick white noise of the increments).
    GyroArw = 2,
    /// Position-fix noise.
    Fix = 3,
    /// Turntable encoder noise (counter based, see [`counter_normal`]).
    Encoder = 4,
    /// Damping velocity reference (log) noise.
    LogNoise = 5,
    /// Waypoints of the named routes ([`crate::truth::routes`]).
    Route = 6,
    /// GNSS-like fixes of the trajectory source (Trajectory.fmu).
    Gnss = 7,
    /// Accelerometer velocity random walk.
    AccelVrw = 8,
    /// Gyro Gauss-Markov bias: initial state and driving noise.
    GyroGm = 9,
    /// Accelerometer Gauss-Markov bias: initial state and driving noise.
    AccelGm = 10,
    /// Height reference noise of the vertical damping loop.
    HeightNoise = 11,
}

/// A seeded normal generator (xoshiro256++ with a ziggurat normal). A
/// decoded one is checked ([`SavedRng`]): never the all-zero state.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(try_from = "SavedRng")]
pub struct Rng {
    inner: Xoshiro256PlusPlus,
}

/// The saved form of an [`Rng`] (the serde form of the generator: its four
/// state words). The all-zero state is refused: xoshiro gives zeros for ever
/// from it (no seed reaches it) and the ziggurat normal sampler never
/// returns on them.
#[derive(Deserialize)]
#[serde(rename = "Rng")]
struct SavedRng {
    inner: SavedXoshiro,
}

#[derive(Deserialize)]
#[serde(rename = "Xoshiro256PlusPlus")]
struct SavedXoshiro {
    s: [u64; 4],
}

impl TryFrom<SavedRng> for Rng {
    type Error = String;
    fn try_from(saved: SavedRng) -> std::result::Result<Self, String> {
        let s = saved.inner.s;
        if s == [0; 4] {
            return Err("random generator state is all zero (no seed gives it)".into());
        }
        let mut seed = [0u8; 32];
        for (chunk, word) in seed.chunks_exact_mut(8).zip(s) {
            chunk.copy_from_slice(&word.to_le_bytes());
        }
        // from_seed reads the words back little-endian (a nonzero seed as is).
        Ok(Rng {
            inner: Xoshiro256PlusPlus::from_seed(seed),
        })
    }
}

impl Rng {
    pub fn new(seed: u64, stream: Stream) -> Self {
        Rng {
            inner: Xoshiro256PlusPlus::seed_from_u64(splitmix(seed ^ splitmix(stream as u64))),
        }
    }
    /// A standard normal draw.
    #[inline(always)]
    pub fn normal(&mut self) -> f64 {
        StandardNormal.sample(&mut self.inner)
    }
    /// Three standard normal draws, x then y then z (inlined: a call's
    /// register saves cost a fifth of the three draws).
    #[inline(always)]
    pub fn normal3(&mut self) -> nalgebra::Vector3<f64> {
        let x = self.normal();
        let y = self.normal();
        nalgebra::Vector3::new(x, y, self.normal())
    }
    #[inline]
    pub fn next_u64(&mut self) -> u64 {
        self.inner.next_u64()
    }
}

/// SplitMix64 (Steele, Lea & Flood 2014), the generator that seeds every
/// stream: small and fast, for test inputs and tools, not for the noise.
#[derive(Debug, Clone)]
pub struct SplitMix64(pub u64);

impl SplitMix64 {
    #[inline]
    pub fn next_u64(&mut self) -> u64 {
        let r = splitmix(self.0);
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        r
    }
    /// Uniform in 0..n (n > 0; modulo bias is negligible for small n).
    #[inline]
    pub fn below(&mut self, n: u64) -> u64 {
        self.next_u64() % n
    }
    /// Uniform in [0, 1) with 53 random bits.
    #[inline]
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[inline]
fn splitmix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A standard normal that is a pure function of (seed, stream, counter):
/// reading an output at tick k never changes any later random number.
pub fn counter_normal(seed: u64, stream: Stream, counter: u64) -> f64 {
    let h = splitmix(splitmix(seed ^ splitmix(stream as u64)) ^ counter);
    let h2 = splitmix(h);
    // Box–Muller on two 53-bit uniforms in (0, 1].
    let u1 = ((h >> 11) as f64 + 1.0) / (1u64 << 53) as f64;
    let u2 = (h2 >> 11) as f64 / (1u64 << 53) as f64;
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn streams_are_reproducible_and_distinct() {
        let mut a = Rng::new(7, Stream::GyroArw);
        let mut b = Rng::new(7, Stream::GyroArw);
        let mut c = Rng::new(7, Stream::Fix);
        let xa: Vec<f64> = (0..5).map(|_| a.normal()).collect();
        let xb: Vec<f64> = (0..5).map(|_| b.normal()).collect();
        let xc: Vec<f64> = (0..5).map(|_| c.normal()).collect();
        assert_eq!(xa, xb);
        assert_ne!(xa, xc);
    }

    #[test]
    fn counter_normal_has_unit_variance() {
        let n = 200_000;
        let (mut s, mut s2) = (0.0, 0.0);
        for k in 0..n {
            let x = counter_normal(3, Stream::Encoder, k);
            s += x;
            s2 += x * x;
        }
        let mean = s / n as f64;
        let var = s2 / n as f64 - mean * mean;
        assert!(
            mean.abs() < 0.01 && (var - 1.0).abs() < 0.02,
            "mean {mean} var {var}"
        );
    }
}

#[cfg(test)]
mod state_tests {
    use super::*;

    /// A decoded all-zero xoshiro state (which gives zeros for ever, and a
    /// ziggurat normal sampler that loops for ever on them) is refused; any
    /// other state decodes to the generator that was saved.
    #[test]
    fn an_all_zero_generator_state_is_refused() {
        let mut r = Rng::new(3, Stream::Fix);
        r.normal();
        let bytes = bincode::serialize(&r).unwrap();
        assert_eq!(bytes.len(), 32);
        let back: Rng = bincode::deserialize(&bytes).unwrap();
        assert_eq!(back, r);
        let e = bincode::deserialize::<Rng>(&[0u8; 32])
            .unwrap_err()
            .to_string();
        assert!(e.contains("all zero"), "{e}");
        let one = [&[1u8][..], &[0u8; 31]].concat();
        assert!(bincode::deserialize::<Rng>(&one).is_ok());
    }
}
