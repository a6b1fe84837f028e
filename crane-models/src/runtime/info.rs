//! What a model tells of itself: its coordinates with their domains, parameters and inputs.

/// The interval a coordinate must stay in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    /// Lower bound, if any.
    pub lower: Option<f64>,
    /// Upper bound, if any.
    pub upper: Option<f64>,
    /// Whether the lower bound itself is valid.
    pub lower_inclusive: bool,
    /// Whether the upper bound itself is valid.
    pub upper_inclusive: bool,
    /// The condition as written in the model file.
    pub text: &'static str,
}

impl Interval {
    /// Whether `x` is inside.
    pub fn contains(&self, x: f64) -> bool {
        let above = |lo: f64| {
            if self.lower_inclusive {
                x >= lo
            } else {
                x > lo
            }
        };
        let below = |hi: f64| {
            if self.upper_inclusive {
                x <= hi
            } else {
                x < hi
            }
        };
        x.is_finite() && self.lower.is_none_or(above) && self.upper.is_none_or(below)
    }
}

/// A generalized coordinate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CoordinateInfo {
    /// Name in the model file.
    pub name: &'static str,
    /// Unit.
    pub unit: &'static str,
    /// Meaning.
    pub doc: &'static str,
    /// Whether a generalized force acts on it.
    pub actuated: bool,
    /// Valid range.
    pub domain: Interval,
}

/// A model parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParameterInfo {
    /// Name in the model file.
    pub name: &'static str,
    /// Unit.
    pub unit: &'static str,
    /// Meaning and source.
    pub doc: &'static str,
    /// The source's value.
    pub default: f64,
}

/// An input u_k: what drives the model through its generalized forces τ = B(q) u + ….
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InputInfo {
    /// Name in the model file (for `actuated = true`, the coordinate's).
    pub name: &'static str,
    /// Unit.
    pub unit: &'static str,
    /// Meaning.
    pub doc: &'static str,
    /// Lower bound, if the model gives one.
    pub min: Option<f64>,
    /// Upper bound, if the model gives one.
    pub max: Option<f64>,
    /// The coordinate this input drives alone with unit gain (its column of B is the
    /// constant e_i), if it does: what a law written for forces on coordinates needs.
    pub acts_on: Option<usize>,
}
