//! Where to sample states and parameters: inside each coordinate's domain, away from
//! its edges, the same rule the CasADi fixture script uses.

use crane_models::runtime::{CoordinateInfo, ParameterInfo};

/// The interval a coordinate is sampled from.
pub fn coordinate_range(info: &CoordinateInfo) -> (f64, f64) {
    match (info.domain.lower, info.domain.upper) {
        (Some(lo), Some(hi)) => {
            let margin = 0.05 * (hi - lo);
            (lo + margin, hi - margin)
        }
        (Some(lo), None) => (lo + 0.1, lo + 3.0),
        (None, Some(hi)) => (hi - 3.0, hi - 0.1),
        (None, None) => (-2.0, 2.0),
    }
}

/// Maps `u` in [0, 1] into the sampling interval of `info`.
pub fn coordinate_at(info: &CoordinateInfo, u: f64) -> f64 {
    let (lo, hi) = coordinate_range(info);
    lo + u * (hi - lo)
}

/// Velocities and accelerations are sampled from [-2, 2].
pub fn rate_at(u: f64) -> f64 {
    -2.0 + 4.0 * u
}

/// A parameter scaled from its default by a factor in [0.5, 2] (`u` in [0, 1]).
pub fn parameter_at(info: &ParameterInfo, u: f64) -> f64 {
    let factor = 0.5 * 4f64.powf(u);
    if info.default == 0.0 {
        0.1 + 0.9 * u
    } else {
        info.default * factor
    }
}

/// Deterministic uniform numbers in [0, 1) (xorshift), so failures reproduce.
pub struct Uniform(pub u64);

impl Uniform {
    /// The next number.
    pub fn draw(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    /// The next whole number below `n` (which must be positive).
    pub fn below(&mut self, n: usize) -> usize {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 % n as u64) as usize
    }
}

/// `text` with one to three random edits: an insertion of one of `inserts`, a deletion of up
/// to 12 characters, or the value after a ` = ` replaced by one of the first ten `inserts`
/// (put the hostile numbers there). For fuzzing files a user writes.
pub fn mutate(rng: &mut Uniform, text: &str, inserts: &[&str]) -> String {
    let mut out = text.to_owned();
    for _ in 0..1 + rng.below(3) {
        let mut at = rng.below(out.len() + 1);
        while !out.is_char_boundary(at) {
            at -= 1;
        }
        match rng.below(3) {
            0 => out.insert_str(at, inserts[rng.below(inserts.len())]),
            1 => {
                let mut end = (at + 1 + rng.below(12)).min(out.len());
                while !out.is_char_boundary(end) {
                    end += 1;
                }
                out.replace_range(at..end, "");
            }
            _ => {
                let values: Vec<usize> = out.match_indices(" = ").map(|(i, _)| i + 3).collect();
                if let Some(&start) = values.get(rng.below(values.len().max(1))) {
                    let end = out[start..]
                        .find(['\n', ',', '}'])
                        .map_or(out.len(), |e| start + e);
                    out.replace_range(start..end, inserts[rng.below(inserts.len().min(10))]);
                }
            }
        }
    }
    out
}
