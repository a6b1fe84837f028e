//! Which values each run of a sweep takes: in, a [`Sweep`] and a run's index; out, the value of
//! every variable in that run. Pure and deterministic, so any part of a sweep, computed on any
//! machine, holds the same rows as the whole: a run depends on its index and the seed alone.
//!
//! Runs are numbered grid point by grid point (the last grid variable fastest), `draws` runs a
//! point. Draw k takes the same random values at every grid point (common random numbers): two
//! gains of a grid are compared on the same drawn cranes, not on different ones.

use super::read::{Sweep, Variation};
use crate::simulate::NoiseSequence;
use std::ops::Range;

/// The number of runs of `sweep`: the grid's points times the draws.
pub fn run_count(sweep: &Sweep) -> usize {
    grid_sizes(sweep).iter().product::<usize>() * sweep.draws
}

fn grid_sizes(sweep: &Sweep) -> Vec<usize> {
    sweep
        .variables
        .iter()
        .filter_map(|v| match &v.variation {
            Variation::Grid(values) => Some(values.len()),
            _ => None,
        })
        .collect()
}

/// The splitmix64 finaliser: spreads a seed and an index over all 64 bits.
fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The values of every variable of `sweep`, in file order, in run `run` (< [`run_count`]).
pub fn values(sweep: &Sweep, run: usize) -> Vec<f64> {
    let draw = run % sweep.draws;
    let mut point = run / sweep.draws;
    let sizes = grid_sizes(sweep);
    // the grid index of each grid variable, the last one fastest
    let mut index = vec![0; sizes.len()];
    for (slot, size) in index.iter_mut().zip(&sizes).rev() {
        *slot = point % size;
        point /= size;
    }
    let mut grid = index.into_iter();
    let mut random = NoiseSequence::new(mix(sweep.seed ^ mix(draw as u64)));
    sweep
        .variables
        .iter()
        .map(|v| match &v.variation {
            Variation::Grid(values) => values[grid.next().expect("one index per grid variable")],
            Variation::Uniform { low, high } => {
                let u = (random.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
                low + (high - low) * u
            }
            Variation::Normal { mean, std } => mean + std * random.next_normal(),
        })
        .collect()
}

/// The i-th of n disjoint, contiguous parts of a sweep (1 ≤ i ≤ n), for a scheduler that fans
/// a sweep out: the parts in order concatenate to the whole.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    index: usize,
    count: usize,
}

impl Shard {
    /// The whole sweep.
    pub const WHOLE: Shard = Shard { index: 1, count: 1 };

    /// Part `index` of `count`, 1-based.
    pub fn new(index: usize, count: usize) -> Result<Shard, String> {
        if count == 0 || index == 0 || index > count {
            return Err(format!(
                "part {index}/{count} does not exist: write i/n with 1 ≤ i ≤ n, e.g. 1/4"
            ));
        }
        Ok(Shard { index, count })
    }

    /// Reads `i/n`, e.g. `3/8`.
    pub fn parse(text: &str) -> Result<Shard, String> {
        let (i, n) = text.split_once('/').ok_or_else(|| {
            format!("`{text}` is not a part: write i/n, e.g. 3/8 for the third of eight")
        })?;
        let number = |s: &str| {
            s.trim().parse::<usize>().map_err(|_| {
                format!("`{text}` is not a part: `{s}` is not a whole number; write i/n, e.g. 3/8")
            })
        };
        Shard::new(number(i)?, number(n)?)
    }

    /// Whether this is the whole sweep.
    pub fn is_whole(self) -> bool {
        self.count == 1
    }

    /// Its index, 1-based.
    pub fn index(self) -> usize {
        self.index
    }

    /// How many parts there are.
    pub fn count(self) -> usize {
        self.count
    }

    /// The runs of this part, of `total`: sizes differ by at most one.
    pub fn runs(self, total: usize) -> Range<usize> {
        let at = |k: usize| (total as u128 * k as u128 / self.count as u128) as usize;
        at(self.index - 1)..at(self.index)
    }
}

#[cfg(test)]
mod tests {
    use super::Shard;

    #[test]
    fn parts_cover_the_whole_without_overlap() {
        for total in [0, 1, 7, 100, 101] {
            for count in 1..=9 {
                let mut next = 0;
                for index in 1..=count {
                    let runs = Shard::new(index, count).unwrap().runs(total);
                    assert_eq!(runs.start, next);
                    assert!(runs.len() <= total / count + 1);
                    next = runs.end;
                }
                assert_eq!(next, total);
            }
        }
    }

    #[test]
    fn parts_are_read_as_i_of_n() {
        assert_eq!(Shard::parse("3/8"), Shard::new(3, 8));
        for bad in ["0/4", "5/4", "1/0", "x/4", "3", "-1/4", "1/4/2"] {
            assert!(Shard::parse(bad).is_err(), "{bad}");
        }
    }
}
