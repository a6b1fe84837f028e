//! Symbolic core: exact polynomials over interned atoms, in one canonical form.
//!
//! In: symbols (coordinates, velocities, parameters, constants) and arithmetic on them.
//! Out: [`Poly`] values that are equal exactly when they are structurally equal after
//! normalisation, so derivation results can be compared and deduplicated.
//!
//! An expression is a sum of monomials with exact rational coefficients; a monomial is a
//! product of atoms raised to integer powers. Atoms are symbols, `sin(u)`, `cos(u)` and
//! roots `u^(1/n)` of polynomials `u` (`n = 1` stands for `1/u` when `u` is a sum), each
//! interned once. The normal form keeps `sin(u)` at most to the first power
//! (`sin² u = 1 − cos² u`), so `sin² + cos² = 1` cancels by construction, and the
//! argument of `sin`/`cos` has a positive leading coefficient (`sin(−u) = −sin u`).

mod poly;

pub use poly::{Coef, Monomial, Poly};

use indexmap::IndexSet;
use num_traits::{One, Signed, ToPrimitive, Zero};
use std::collections::HashMap;

/// Index of a symbol in an [`Algebra`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct SymId(pub u32);

/// Index of an interned atom in an [`Algebra`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct AtomId(pub u32);

/// What a symbol stands for; decides how it is read in generated code.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum SymKind {
    /// Generalized coordinate `q[i]`.
    Coordinate(usize),
    /// Generalized velocity `qd[i]`.
    Velocity(usize),
    /// Model parameter (a field of `Params`).
    Parameter(usize),
    /// The constant π.
    Pi,
    /// A bound variable local to one computation (e.g. an integration variable).
    Local,
}

/// A named symbol.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Symbol {
    /// Name as written in the model file (velocities get `<q>_dot`).
    pub name: String,
    /// Role of the symbol.
    pub kind: SymKind,
}

/// An interned atom: the non-polynomial building blocks of a [`Poly`].
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Atom {
    /// A symbol.
    Sym(SymId),
    /// `sin(u)`, `u` with positive leading coefficient.
    Sin(Poly),
    /// `cos(u)`, `u` with positive leading coefficient.
    Cos(Poly),
    /// `u^(1/n)`; for `n = 1` only ever raised to negative powers (a reciprocal).
    Root(Poly, u32),
}

/// Why an operation cannot be done symbolically.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum AlgebraError {
    /// Division by a polynomial that is identically zero.
    DivisionByZero,
    /// An exponent too large to expand.
    ExponentTooLarge,
    /// The expression grew past the term limit.
    TooManyTerms(usize),
    /// The derivation did more term multiplications than the work limit.
    TooMuchWork(u64),
}

impl std::fmt::Display for AlgebraError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            AlgebraError::DivisionByZero => write!(f, "division by zero"),
            AlgebraError::ExponentTooLarge => {
                write!(f, "exponent too large to expand (at most {MAX_EXPONENT})")
            }
            AlgebraError::TooManyTerms(n) => write!(
                f,
                "expression grew to more than {n} terms; the derivation would explode"
            ),
            AlgebraError::TooMuchWork(n) => write!(
                f,
                "the derivation took more than {n} term multiplications; the model is too large to derive"
            ),
        }
    }
}

/// Largest integer exponent that is expanded.
pub const MAX_EXPONENT: i64 = 64;
/// Largest number of terms one polynomial may have before a derivation is stopped.
pub const MAX_TERMS: usize = 200_000;
/// Most term-by-term multiplications one derivation may do: under a second of work, while
/// the largest model here (the bifilar payload) needs about 4,400.
pub const MAX_WORK: u64 = 20_000_000;

/// Symbol table, atom interner and derivative caches: everything a derivation shares.
pub struct Algebra {
    max_terms: usize,
    work: u64,
    symbols: Vec<Symbol>,
    atoms: IndexSet<Atom>,
    /// `sin(u)` atom → `cos(u)` atom, for the `sin² = 1 − cos²` rewrite.
    sin_to_cos: HashMap<AtomId, AtomId>,
    atom_derivatives: HashMap<(AtomId, SymId), Poly>,
}

impl Default for Algebra {
    fn default() -> Self {
        Self::with_term_limit(MAX_TERMS)
    }
}

impl Algebra {
    /// An empty algebra with the default term limit [`MAX_TERMS`].
    pub fn new() -> Self {
        Self::default()
    }

    /// An empty algebra that refuses polynomials of more than `max_terms` terms.
    pub fn with_term_limit(max_terms: usize) -> Self {
        Algebra {
            max_terms,
            work: 0,
            symbols: Vec::new(),
            atoms: IndexSet::new(),
            sin_to_cos: HashMap::new(),
            atom_derivatives: HashMap::new(),
        }
    }

    /// Adds a symbol and returns it as a polynomial and as an id.
    pub fn symbol(&mut self, name: &str, kind: SymKind) -> (SymId, Poly) {
        let id = SymId(self.symbols.len() as u32);
        self.symbols.push(Symbol {
            name: name.to_owned(),
            kind,
        });
        let atom = self.intern(Atom::Sym(id));
        (id, Poly::atom(atom))
    }

    /// The symbol behind `id`.
    pub fn sym(&self, id: SymId) -> &Symbol {
        &self.symbols[id.0 as usize]
    }

    /// The atom behind `id`.
    pub fn atom(&self, id: AtomId) -> &Atom {
        self.atoms
            .get_index(id.0 as usize)
            .expect("atom ids come from this algebra")
    }

    /// Number of interned atoms; atom ids are `0..atom_count()` in creation order.
    pub fn atom_count(&self) -> usize {
        self.atoms.len()
    }

    fn intern(&mut self, atom: Atom) -> AtomId {
        let (index, _) = self.atoms.insert_full(atom);
        AtomId(index as u32)
    }

    /// `a + b`.
    pub fn add(&self, a: &Poly, b: &Poly) -> Poly {
        a.add(b)
    }

    /// `a − b`.
    pub fn sub(&self, a: &Poly, b: &Poly) -> Poly {
        a.add(&b.scale(&-Coef::one()))
    }

    /// `a · b` in normal form.
    pub fn mul(&mut self, a: &Poly, b: &Poly) -> Result<Poly, AlgebraError> {
        self.work += (a.len() * b.len()) as u64;
        if self.work > MAX_WORK {
            return Err(AlgebraError::TooMuchWork(MAX_WORK));
        }
        let mut acc: HashMap<Monomial, Coef> = HashMap::new();
        for (ma, ca) in a.terms() {
            for (mb, cb) in b.terms() {
                let m = ma.mul(mb);
                let c = ca * cb;
                if self.needs_reduction(&m) {
                    let reduced = self.reduce(m)?;
                    for (rm, rc) in reduced.terms() {
                        *acc.entry(rm.clone()).or_insert_with(Coef::zero) += rc * &c;
                    }
                } else {
                    *acc.entry(m).or_insert_with(Coef::zero) += c;
                }
            }
            if acc.len() > self.max_terms {
                return Err(AlgebraError::TooManyTerms(self.max_terms));
            }
        }
        Ok(Poly::from_terms(acc))
    }

    /// `a^n` for an integer `n` (negative powers of sums become reciprocal atoms).
    pub fn powi(&mut self, a: &Poly, n: i64) -> Result<Poly, AlgebraError> {
        if n.abs() > MAX_EXPONENT {
            return Err(AlgebraError::ExponentTooLarge);
        }
        if n == 0 {
            return Ok(Poly::constant(Coef::one()));
        }
        if n < 0 {
            let inv = self.recip(a)?;
            return self.powi(&inv, -n);
        }
        let mut result = Poly::constant(Coef::one());
        let mut base = a.clone();
        let mut k = n;
        while k > 0 {
            if k & 1 == 1 {
                result = self.mul(&result, &base)?;
            }
            k >>= 1;
            if k > 0 {
                base = self.mul(&base, &base)?;
            }
        }
        Ok(result)
    }

    /// `1 / a`.
    pub fn recip(&mut self, a: &Poly) -> Result<Poly, AlgebraError> {
        if a.is_zero() {
            return Err(AlgebraError::DivisionByZero);
        }
        if let Some((m, c)) = a.single_term() {
            // A monomial inverts exactly: negate every exponent.
            let inv = m.pow(-1);
            let p = Poly::from_terms([(inv, c.recip())]);
            return self.normalize(p);
        }
        // Pull out the rational content so `1/(2a + 2b)` and `1/(a + b)` share one atom.
        let (content, primitive) = a.primitive_part();
        let atom = self.intern(Atom::Root(primitive, 1));
        Ok(Poly::from_terms([(
            Monomial::from_pairs(vec![(atom, -1)]),
            content.recip(),
        )]))
    }

    /// `a / b`.
    pub fn div(&mut self, a: &Poly, b: &Poly) -> Result<Poly, AlgebraError> {
        let inv = self.recip(b)?;
        self.mul(a, &inv)
    }

    /// `a^(p/q)` for a rational exponent.
    pub fn powr(&mut self, a: &Poly, exponent: &Coef) -> Result<Poly, AlgebraError> {
        let p = exponent
            .numer()
            .to_i64()
            .ok_or(AlgebraError::ExponentTooLarge)?;
        let q = exponent
            .denom()
            .to_i64()
            .ok_or(AlgebraError::ExponentTooLarge)?;
        if q == 1 {
            return self.powi(a, p);
        }
        if q > MAX_EXPONENT || p.abs() > MAX_EXPONENT * q {
            return Err(AlgebraError::ExponentTooLarge);
        }
        if a.is_zero() {
            return if p > 0 {
                Ok(Poly::zero())
            } else {
                Err(AlgebraError::DivisionByZero)
            };
        }
        let atom = self.intern(Atom::Root(a.clone(), q as u32));
        let p32 = p as i32;
        self.normalize(Poly::from_terms([(
            Monomial::from_pairs(vec![(atom, p32)]),
            Coef::one(),
        )]))
    }

    /// `sqrt(a)`.
    pub fn sqrt(&mut self, a: &Poly) -> Result<Poly, AlgebraError> {
        self.powr(a, &Coef::new(1.into(), 2.into()))
    }

    /// `sin(u)` in normal form.
    pub fn sin(&mut self, u: &Poly) -> Poly {
        if u.is_zero() {
            return Poly::zero();
        }
        let (negative, arg) = canonical_sign(u);
        let (sin, _) = self.sin_cos_atoms(arg);
        let s = Poly::atom(sin);
        if negative { s.scale(&-Coef::one()) } else { s }
    }

    /// `cos(u)` in normal form.
    pub fn cos(&mut self, u: &Poly) -> Poly {
        if u.is_zero() {
            return Poly::constant(Coef::one());
        }
        let (_, arg) = canonical_sign(u);
        let (_, cos) = self.sin_cos_atoms(arg);
        Poly::atom(cos)
    }

    fn sin_cos_atoms(&mut self, arg: Poly) -> (AtomId, AtomId) {
        let sin = self.intern(Atom::Sin(arg.clone()));
        let cos = self.intern(Atom::Cos(arg));
        self.sin_to_cos.insert(sin, cos);
        (sin, cos)
    }

    /// Every (sin u, cos u) atom pair, in creation order.
    pub fn trig_pairs(&self) -> Vec<(AtomId, AtomId)> {
        let mut pairs: Vec<(AtomId, AtomId)> =
            self.sin_to_cos.iter().map(|(&s, &c)| (s, c)).collect();
        pairs.sort();
        pairs
    }

    /// `p` with every `cos^e u` (e ≥ 2) written as `cos^(e mod 2) u · (1 − sin² u)^(e div 2)`:
    /// the same value in the other trigonometric basis, outside the normal form. The
    /// simplify stage keeps whichever basis has fewer terms.
    pub fn cos_squares_to_sin(p: &Poly, sin: AtomId, cos: AtomId) -> Poly {
        let mut terms = Vec::new();
        for (m, c) in p.terms() {
            let e = m.exponent(cos);
            if e < 2 {
                terms.push((m.clone(), c.clone()));
                continue;
            }
            let k = e / 2;
            let base = m
                .without(cos)
                .mul(&Monomial::from_pairs(vec![(cos, e % 2)]));
            // (1 − s²)^k = Σ_j C(k, j) (−1)^j s^(2j)
            let mut binomial = Coef::one();
            for j in 0..=k {
                let sign = if j % 2 == 0 {
                    Coef::one()
                } else {
                    -Coef::one()
                };
                let power = Monomial::from_pairs(vec![(sin, 2 * j)]);
                terms.push((base.mul(&power), c * &binomial * sign));
                binomial = binomial * Coef::from_integer((k - j).into())
                    / Coef::from_integer((j + 1).into());
            }
        }
        Poly::from_terms(terms)
    }

    fn needs_reduction(&self, m: &Monomial) -> bool {
        m.factors().iter().any(|&(a, e)| match self.atom(a) {
            Atom::Sin(_) => e >= 2,
            Atom::Root(_, n) => e >= *n as i32,
            _ => false,
        })
    }

    /// Rewrites `sin^k` (k ≥ 2) and `root(u, n)^k` (k ≥ n) in one monomial.
    fn reduce(&mut self, m: Monomial) -> Result<Poly, AlgebraError> {
        let mut kept = Vec::new();
        let mut extra = Poly::constant(Coef::one());
        for &(a, e) in m.factors() {
            match self.atom(a).clone() {
                Atom::Sin(_) if e >= 2 => {
                    let cos = self.sin_to_cos[&a];
                    // sin^e = sin^(e mod 2) · (1 − cos²)^(e div 2)
                    let one_minus_cos2 = Poly::constant(Coef::one()).add(&Poly::from_terms([(
                        Monomial::from_pairs(vec![(cos, 2)]),
                        -Coef::one(),
                    )]));
                    let f = self.powi(&one_minus_cos2, (e / 2) as i64)?;
                    extra = self.mul(&extra, &f)?;
                    if e % 2 == 1 {
                        kept.push((a, 1));
                    }
                }
                Atom::Root(u, n) if e >= n as i32 => {
                    let n = n as i32;
                    let f = self.powi(&u, (e / n) as i64)?;
                    extra = self.mul(&extra, &f)?;
                    if e % n != 0 {
                        kept.push((a, e % n));
                    }
                }
                _ => kept.push((a, e)),
            }
        }
        let rest = Poly::from_terms([(Monomial::from_pairs(kept), Coef::one())]);
        self.mul(&rest, &extra)
    }

    /// Brings a polynomial built from raw monomials into normal form.
    pub fn normalize(&mut self, p: Poly) -> Result<Poly, AlgebraError> {
        self.mul(&p, &Poly::constant(Coef::one()))
    }

    /// ∂p/∂s.
    pub fn diff(&mut self, p: &Poly, s: SymId) -> Result<Poly, AlgebraError> {
        let mut result = Poly::zero();
        for (m, c) in p.terms() {
            for (index, &(a, e)) in m.factors().iter().enumerate() {
                let da = self.diff_atom(a, s)?;
                if da.is_zero() {
                    continue;
                }
                let rest = m.with_exponent_at(index, e - 1);
                let term = Poly::from_terms([(rest, c * Coef::from_integer(e.into()))]);
                let product = self.mul(&term, &da)?;
                result = result.add(&product);
                if result.len() > self.max_terms {
                    return Err(AlgebraError::TooManyTerms(self.max_terms));
                }
            }
        }
        Ok(result)
    }

    fn diff_atom(&mut self, a: AtomId, s: SymId) -> Result<Poly, AlgebraError> {
        if let Some(d) = self.atom_derivatives.get(&(a, s)) {
            return Ok(d.clone());
        }
        let d = match self.atom(a).clone() {
            Atom::Sym(id) => {
                if id == s {
                    Poly::constant(Coef::one())
                } else {
                    Poly::zero()
                }
            }
            Atom::Sin(u) => {
                let du = self.diff(&u, s)?;
                let cos = Poly::atom(self.sin_to_cos[&a]);
                self.mul(&cos, &du)?
            }
            Atom::Cos(u) => {
                let du = self.diff(&u, s)?;
                let sin = self.sin(&u);
                self.mul(&sin.scale(&-Coef::one()), &du)?
            }
            Atom::Root(u, n) => {
                // d/ds u^(1/n) = (1/n) · u^(1/n) · u^(-1) · du/ds
                let du = self.diff(&u, s)?;
                if du.is_zero() {
                    Poly::zero()
                } else {
                    let own = Poly::from_terms([(
                        Monomial::from_pairs(vec![(a, 1 - n as i32)]),
                        Coef::new(1.into(), (n as i64).into()),
                    )]);
                    let own = self.normalize(own)?;
                    self.mul(&own, &du)?
                }
            }
        };
        self.atom_derivatives.insert((a, s), d.clone());
        Ok(d)
    }

    /// Whether any atom of `p` (recursively, through arguments) is one of `syms`.
    pub fn depends_on(&self, p: &Poly, syms: &dyn Fn(SymId) -> bool) -> bool {
        p.terms().iter().any(|(m, _)| {
            m.factors()
                .iter()
                .any(|&(a, _)| self.atom_depends_on(a, syms))
        })
    }

    fn atom_depends_on(&self, a: AtomId, syms: &dyn Fn(SymId) -> bool) -> bool {
        match self.atom(a) {
            Atom::Sym(id) => syms(*id),
            Atom::Sin(u) | Atom::Cos(u) | Atom::Root(u, _) => self.depends_on(u, syms),
        }
    }

    /// Whether `p` has an atom other than a plain symbol that depends on one of `syms`
    /// (e.g. a velocity inside `sin`).
    pub fn has_nonpolynomial_dependence(&self, p: &Poly, syms: &dyn Fn(SymId) -> bool) -> bool {
        p.terms().iter().any(|(m, _)| {
            m.factors().iter().any(|&(a, _)| {
                !matches!(self.atom(a), Atom::Sym(_)) && self.atom_depends_on(a, syms)
            })
        })
    }

    /// `p` with symbol `s` replaced by the constant `value`.
    pub fn substitute(&mut self, p: &Poly, s: SymId, value: &Poly) -> Result<Poly, AlgebraError> {
        let mut result = Poly::zero();
        for (m, c) in p.terms() {
            let mut term = Poly::constant(c.clone());
            for &(a, e) in m.factors() {
                let base = self.substitute_atom(a, s, value)?;
                let f = self.powi(&base, e as i64)?;
                term = self.mul(&term, &f)?;
            }
            result = result.add(&term);
        }
        Ok(result)
    }

    fn substitute_atom(&mut self, a: AtomId, s: SymId, value: &Poly) -> Result<Poly, AlgebraError> {
        Ok(match self.atom(a).clone() {
            Atom::Sym(id) if id == s => value.clone(),
            Atom::Sym(_) => Poly::atom(a),
            Atom::Sin(u) => {
                let u = self.substitute(&u, s, value)?;
                self.sin(&u)
            }
            Atom::Cos(u) => {
                let u = self.substitute(&u, s, value)?;
                self.cos(&u)
            }
            Atom::Root(u, n) => {
                let u = self.substitute(&u, s, value)?;
                if n == 1 {
                    self.recip(&u)?
                } else {
                    self.powr(&u, &Coef::new(1.into(), (n as i64).into()))?
                }
            }
        })
    }

    /// Human-readable form, for diagnostics and tests.
    pub fn display(&self, p: &Poly) -> String {
        if p.is_zero() {
            return "0".to_owned();
        }
        let mut out = String::new();
        for (index, (m, c)) in p.terms().iter().enumerate() {
            let negative = c.is_negative();
            let magnitude = c.abs();
            if index == 0 {
                if negative {
                    out.push('-');
                }
            } else {
                out.push_str(if negative { " - " } else { " + " });
            }
            let mut factors: Vec<String> = Vec::new();
            if !magnitude.is_one() || m.factors().is_empty() {
                factors.push(magnitude.to_string());
            }
            for &(a, e) in m.factors() {
                let base = self.display_atom(a);
                factors.push(if e == 1 { base } else { format!("{base}^{e}") });
            }
            out.push_str(&factors.join("*"));
        }
        out
    }

    fn display_atom(&self, a: AtomId) -> String {
        match self.atom(a) {
            Atom::Sym(id) => self.sym(*id).name.clone(),
            Atom::Sin(u) => format!("sin({})", self.display(u)),
            Atom::Cos(u) => format!("cos({})", self.display(u)),
            Atom::Root(u, 1) => format!("({})", self.display(u)),
            Atom::Root(u, n) => format!("({})^(1/{n})", self.display(u)),
        }
    }
}

/// ∫ p ds over [lo, hi] for `p` polynomial in the symbol `s` (non-negative integer powers,
/// `s` nowhere else). `Err(None)` when `p` is not polynomial in `s`.
pub fn integrate_polynomial(
    alg: &mut Algebra,
    p: &Poly,
    s: SymId,
    lo: &Poly,
    hi: &Poly,
) -> Result<Poly, Option<AlgebraError>> {
    let is_s = |x: SymId| x == s;
    if alg.has_nonpolynomial_dependence(p, &is_s) {
        return Err(None);
    }
    let s_atom = alg
        .atoms
        .get_index_of(&Atom::Sym(s))
        .map(|i| AtomId(i as u32));
    let mut result = Poly::zero();
    for (m, c) in p.terms() {
        let k = s_atom.map_or(0, |a| m.exponent(a));
        if k < 0 {
            return Err(None);
        }
        let rest = match s_atom {
            Some(a) => m.without(a),
            None => m.clone(),
        };
        // ∫ s^k ds = (hi^(k+1) − lo^(k+1)) / (k + 1)
        let upper = alg.powi(hi, k as i64 + 1)?;
        let lower = alg.powi(lo, k as i64 + 1)?;
        let antiderivative = upper
            .add(&lower.scale(&-Coef::one()))
            .scale(&Coef::new(1.into(), (k as i64 + 1).into()));
        let term = Poly::from_terms([(rest, c.clone())]);
        let product = alg.mul(&term, &antiderivative)?;
        result = result.add(&product);
    }
    Ok(result)
}

/// Splits `u` into (was negated, `±u` with positive leading coefficient).
fn canonical_sign(u: &Poly) -> (bool, Poly) {
    match u.terms().first() {
        Some((_, c)) if c.is_negative() => (true, u.scale(&-Coef::one())),
        _ => (false, u.clone()),
    }
}

#[cfg(test)]
mod tests;
