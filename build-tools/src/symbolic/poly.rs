//! Sparse polynomials over interned atoms, with exact rational coefficients.

use super::AtomId;
use dashu_base::{BitTest, Gcd, UnsignedAbs};
use dashu_int::{IBig, UBig};
use num_traits::{One, Signed, Zero};
// Fx is several times faster than the default SipHash on the small keys the derivation
// hashes, and nothing here depends on iteration order
use rustc_hash::FxHashMap as HashMap;

/// Exact rational coefficient, in lowest terms. dashu's rationals keep numbers of up to two
/// machine words inline: the derivation's coefficients are almost all that small, and
/// arithmetic on them then allocates nothing.
pub type Coef = dashu_ratio::RBig;

/// `numerator / denominator` in lowest terms.
pub(crate) fn ratio(numerator: i64, denominator: u64) -> Coef {
    Coef::from_parts(numerator.into(), denominator.into())
}

/// The bit lengths of the magnitudes of `c`'s numerator and denominator.
pub(crate) fn bits(c: &Coef) -> (u64, u64) {
    let length = |n: usize| n as u64;
    (
        length(c.numerator().unsigned_abs().bit_len()),
        length(c.denominator().bit_len()),
    )
}

/// A product of atoms with nonzero integer exponents, sorted by atom id.
#[derive(Clone, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Monomial(Vec<(AtomId, i32)>);

impl Monomial {
    /// The empty product, 1.
    pub(crate) fn one() -> Self {
        Monomial(Vec::new())
    }

    /// From (atom, exponent) pairs in any order; zero exponents are dropped, repeats merged.
    pub(crate) fn from_pairs(mut pairs: Vec<(AtomId, i32)>) -> Self {
        pairs.sort_by_key(|&(a, _)| a);
        let mut merged: Vec<(AtomId, i32)> = Vec::with_capacity(pairs.len());
        for (a, e) in pairs {
            match merged.last_mut() {
                Some((last, exponent)) if *last == a => *exponent += e,
                _ => merged.push((a, e)),
            }
        }
        merged.retain(|&(_, e)| e != 0);
        Monomial(merged)
    }

    /// The (atom, exponent) factors, sorted by atom.
    pub(crate) fn factors(&self) -> &[(AtomId, i32)] {
        &self.0
    }

    /// Exponent of `atom` (0 when absent).
    pub(crate) fn exponent(&self, atom: AtomId) -> i32 {
        self.0
            .binary_search_by_key(&atom, |&(a, _)| a)
            .map(|i| self.0[i].1)
            .unwrap_or(0)
    }

    /// Product of two monomials.
    pub(crate) fn mul(&self, other: &Monomial) -> Monomial {
        let (a, b) = (&self.0, &other.0);
        let mut out = Vec::with_capacity(a.len() + b.len());
        let (mut i, mut j) = (0, 0);
        while i < a.len() && j < b.len() {
            match a[i].0.cmp(&b[j].0) {
                std::cmp::Ordering::Less => {
                    out.push(a[i]);
                    i += 1;
                }
                std::cmp::Ordering::Greater => {
                    out.push(b[j]);
                    j += 1;
                }
                std::cmp::Ordering::Equal => {
                    let e = a[i].1 + b[j].1;
                    if e != 0 {
                        out.push((a[i].0, e));
                    }
                    i += 1;
                    j += 1;
                }
            }
        }
        out.extend_from_slice(&a[i..]);
        out.extend_from_slice(&b[j..]);
        Monomial(out)
    }

    /// Every exponent multiplied by `k`.
    pub(crate) fn pow(&self, k: i32) -> Monomial {
        Monomial::from_pairs(self.0.iter().map(|&(a, e)| (a, e * k)).collect())
    }

    /// This monomial with the factor at `index` given exponent `e`.
    pub(crate) fn with_exponent_at(&self, index: usize, e: i32) -> Monomial {
        let mut f = self.0.clone();
        if e == 0 {
            f.remove(index);
        } else {
            f[index].1 = e;
        }
        Monomial(f)
    }

    /// This monomial without `atom`.
    pub(crate) fn without(&self, atom: AtomId) -> Monomial {
        Monomial(self.0.iter().copied().filter(|&(a, _)| a != atom).collect())
    }

    /// Common factor of two monomials (minimum exponent of each shared atom, same sign only).
    pub(crate) fn gcd(&self, other: &Monomial) -> Monomial {
        let mut out = Vec::new();
        for &(a, e) in &self.0 {
            let f = other.exponent(a);
            if e > 0 && f > 0 {
                out.push((a, e.min(f)));
            } else if e < 0 && f < 0 {
                out.push((a, e.max(f)));
            }
        }
        Monomial(out)
    }

    /// `self / other`, exponent by exponent.
    pub(crate) fn div(&self, other: &Monomial) -> Monomial {
        self.mul(&other.pow(-1))
    }
}

/// A polynomial: terms sorted by monomial, no zero coefficients.
#[derive(Clone, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Poly(Vec<(Monomial, Coef)>);

impl Poly {
    /// 0.
    pub(crate) fn zero() -> Self {
        Poly(Vec::new())
    }

    /// A rational constant.
    pub(crate) fn constant(c: Coef) -> Self {
        Poly::from_terms([(Monomial::one(), c)])
    }

    /// An integer constant.
    pub(crate) fn int(n: i64) -> Self {
        Poly::constant(Coef::from(n))
    }

    /// A single atom.
    pub(crate) fn atom(a: AtomId) -> Self {
        Poly(vec![(Monomial(vec![(a, 1)]), Coef::one())])
    }

    /// From terms in any order; like monomials are collected, zero terms dropped.
    pub(crate) fn from_terms(terms: impl IntoIterator<Item = (Monomial, Coef)>) -> Self {
        let mut acc: HashMap<Monomial, Coef> = HashMap::default();
        for (m, c) in terms {
            *acc.entry(m).or_insert_with(Coef::zero) += c;
        }
        let mut v: Vec<(Monomial, Coef)> = acc.into_iter().filter(|(_, c)| !c.is_zero()).collect();
        v.sort_by(|a, b| a.0.cmp(&b.0));
        Poly(v)
    }

    /// The terms, sorted by monomial.
    pub(crate) fn terms(&self) -> &[(Monomial, Coef)] {
        &self.0
    }

    /// Number of terms.
    pub(crate) fn len(&self) -> usize {
        self.0.len()
    }

    /// Whether this is 0.
    pub(crate) fn is_zero(&self) -> bool {
        self.0.is_empty()
    }

    /// `Some(c)` when this is a constant (0 included).
    pub(crate) fn as_constant(&self) -> Option<Coef> {
        match self.0.as_slice() {
            [] => Some(Coef::zero()),
            [(m, c)] if m.factors().is_empty() => Some(c.clone()),
            _ => None,
        }
    }

    /// The only term, when there is exactly one.
    pub(crate) fn single_term(&self) -> Option<(&Monomial, &Coef)> {
        match self.0.as_slice() {
            [(m, c)] => Some((m, c)),
            _ => None,
        }
    }

    /// `self + other` (sorted merge).
    pub(crate) fn add(&self, other: &Poly) -> Poly {
        let (a, b) = (&self.0, &other.0);
        let mut out = Vec::with_capacity(a.len() + b.len());
        let (mut i, mut j) = (0, 0);
        while i < a.len() && j < b.len() {
            match a[i].0.cmp(&b[j].0) {
                std::cmp::Ordering::Less => {
                    out.push(a[i].clone());
                    i += 1;
                }
                std::cmp::Ordering::Greater => {
                    out.push(b[j].clone());
                    j += 1;
                }
                std::cmp::Ordering::Equal => {
                    let c = &a[i].1 + &b[j].1;
                    if !c.is_zero() {
                        out.push((a[i].0.clone(), c));
                    }
                    i += 1;
                    j += 1;
                }
            }
        }
        out.extend_from_slice(&a[i..]);
        out.extend_from_slice(&b[j..]);
        Poly(out)
    }

    /// `c · self`.
    pub(crate) fn scale(&self, c: &Coef) -> Poly {
        if c.is_zero() {
            return Poly::zero();
        }
        Poly(self.0.iter().map(|(m, k)| (m.clone(), k * c)).collect())
    }

    /// (content, primitive part): `self = content · primitive`, the primitive part has
    /// coprime integer coefficients and a positive leading coefficient.
    pub(crate) fn primitive_part(&self) -> (Coef, Poly) {
        let mut num_gcd = UBig::ZERO;
        let mut den_lcm = UBig::ONE;
        for (_, c) in &self.0 {
            num_gcd = (&num_gcd).gcd(&c.numerator().unsigned_abs());
            let d = c.denominator();
            den_lcm = &den_lcm / (&den_lcm).gcd(d) * d;
        }
        let mut content = Coef::from_parts(IBig::from(num_gcd), den_lcm);
        if self.0.first().is_some_and(|(_, c)| c.is_negative()) {
            content = -content;
        }
        if content.is_zero() {
            return (Coef::one(), self.clone());
        }
        let inv = Coef::ONE / &content;
        (content, self.scale(&inv))
    }

    /// Coefficient polynomial of the monomial `m` in the atoms `vars`: the sum of the
    /// terms whose exponents in `vars` equal those of `m`, with those factors removed.
    pub(crate) fn coefficient_of(&self, vars: &[AtomId], m: &Monomial) -> Poly {
        Poly::from_terms(self.0.iter().filter_map(|(n, c)| {
            let matches = vars.iter().all(|&v| n.exponent(v) == m.exponent(v));
            matches.then(|| {
                let mut rest = n.clone();
                for &v in vars {
                    rest = rest.without(v);
                }
                (rest, c.clone())
            })
        }))
    }
}
