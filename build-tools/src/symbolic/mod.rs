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
pub(crate) use poly::{bits, ratio};

type IndexSet<T> = indexmap::IndexSet<T, rustc_hash::FxBuildHasher>;
use num_traits::{One, Signed, Zero};
// Fx is several times faster than the default SipHash on the small keys the derivation
// hashes, and nothing here depends on iteration order
use rustc_hash::FxHashMap as HashMap;
use std::time::{Duration, Instant};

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
    /// Generalized acceleration `qdd[i]`, an argument of the inverse dynamics.
    Acceleration(usize),
    /// Model parameter (a field of `Params`).
    Parameter(usize),
    /// Input `u[i]`, an argument of the generalized forces.
    Input(usize),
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
    /// `f(u)` for a scalar function of [`Elementary`]; for odd functions `u` has a positive
    /// leading coefficient.
    Apply(Elementary, Poly),
}

/// The scalar functions friction and drag laws need, beyond sin, cos and roots.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Elementary {
    /// `tanh(u)`, odd; d tanh u = (1 − tanh² u) du.
    Tanh,
    /// `exp(u)`; d exp u = exp u du.
    Exp,
    /// `|u|`, even; d|u| = sign(u) du.
    Abs,
    /// `sign(u)`, odd, only as the derivative of `|u|`; its own derivative is zero (it is
    /// constant wherever it is differentiable).
    Sign,
    /// `√max(u, 0)`: `norm(v)` with u = |v|², and `sqrt` of a sum of squares. Rounding can
    /// leave an expanded sum of squares slightly negative, where a plain square root is
    /// NaN; d√u = ½ du · (1/√u), the reciprocal taken as 0 at u ≤ 0, so the derivative
    /// of |v| is the subgradient 0 at v = 0 (as `abs` takes ±1 at 0).
    RootOfSquares,
    /// `1/√u` for u > 0 and 0 for u ≤ 0, only as the derivative of [`Self::RootOfSquares`];
    /// d(1/√u) = −½ du · (1/√u)³.
    ReciprocalRootOfSquares,
}

impl Elementary {
    /// Its name in expressions and in diagnostics.
    pub fn name(self) -> &'static str {
        match self {
            Elementary::Tanh => "tanh",
            Elementary::Exp => "exp",
            Elementary::Abs => "abs",
            Elementary::Sign => "sign",
            Elementary::RootOfSquares => "norm",
            Elementary::ReciprocalRootOfSquares => "reciprocal_norm",
        }
    }

    /// Its value in `f64`; `sign` as Rust's `signum` (±1 at zero, a subgradient of `|u|`).
    pub fn eval(self, x: f64) -> f64 {
        match self {
            Elementary::Tanh => x.tanh(),
            Elementary::Exp => x.exp(),
            Elementary::Abs => x.abs(),
            Elementary::Sign => x.signum(),
            Elementary::RootOfSquares => x.max(0.0).sqrt(),
            Elementary::ReciprocalRootOfSquares => {
                if x > 0.0 {
                    1.0 / x.sqrt()
                } else {
                    0.0
                }
            }
        }
    }
}

/// Why an operation cannot be done symbolically.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum AlgebraError {
    /// Division by a polynomial that is identically zero.
    DivisionByZero,
    /// An exponent too large to expand, or a power whose exponent would pass [`MAX_POWER`].
    ExponentTooLarge,
    /// A coefficient grew past [`MAX_COEFFICIENT_BITS`].
    CoefficientTooLarge,
    /// Functions nested deeper than [`MAX_NESTING`] (e.g. a chain of `let`s of `sin`).
    NestedTooDeep,
    /// The expression grew past the term limit.
    TooManyTerms(usize),
    /// The derivation did more work than the budget allows.
    TooMuchWork(u64),
    /// The derivation ran past its wall-clock limit.
    TooSlow(Duration),
    /// A function of a constant whose value no `f64` holds, e.g. `exp(710)`.
    NotFinite(String),
}

impl std::fmt::Display for AlgebraError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            AlgebraError::DivisionByZero => write!(f, "division by zero"),
            AlgebraError::ExponentTooLarge => write!(
                f,
                "exponent too large to expand (at most {MAX_EXPONENT} for one power, {MAX_POWER} in all)"
            ),
            AlgebraError::CoefficientTooLarge => write!(
                f,
                "a constant grew past {MAX_COEFFICIENT_BITS} bits; no f64 could hold it"
            ),
            AlgebraError::NestedTooDeep => {
                write!(f, "functions are nested more than {MAX_NESTING} deep")
            }
            AlgebraError::TooManyTerms(n) => write!(
                f,
                "expression grew to more than {n} terms; the derivation would explode"
            ),
            AlgebraError::TooMuchWork(n) => write!(
                f,
                "the derivation needed more than {n} units of work; the model is too large to derive"
            ),
            AlgebraError::TooSlow(limit) => write!(
                f,
                "the derivation took longer than {} s; the model is too large to derive",
                limit.as_secs()
            ),
            AlgebraError::NotFinite(value) => write!(
                f,
                "{value} has no finite f64 value (f64 reaches to about 1.8e308)"
            ),
        }
    }
}

/// Largest integer exponent of one power that is expanded (`(a + b)^64`).
pub const MAX_EXPONENT: i64 = 64;
/// Largest exponent of an atom in any monomial; also keeps exponent arithmetic far from
/// overflowing `i32`, so an exponent can never wrap.
pub const MAX_POWER: i32 = 4096;
/// Largest numerator or denominator of a coefficient, in bits (f64 ends near 1024).
pub const MAX_COEFFICIENT_BITS: u64 = 8192;
/// Deepest nesting of sin, cos and roots inside each other.
pub const MAX_NESTING: u32 = 64;
/// Largest number of terms one polynomial may have before a derivation is stopped.
pub const MAX_TERMS: usize = 200_000;
/// Most work one model may take, in units of about one factor of one term touched by a
/// product or a sum. The largest models here need about 0.6 million; this budget is a few
/// seconds of work, and [`MAX_TIME`] stops whatever it does not catch.
pub const MAX_WORK: u64 = 10_000_000;
/// Wall-clock limit of one model's derivation.
pub const MAX_TIME: Duration = Duration::from_secs(6);

/// Work done so far against the limits: a deterministic count, and a wall-clock backstop.
#[derive(Clone, Debug)]
pub struct Budget {
    work: u64,
    limit: u64,
    started: Instant,
    time_limit: Duration,
}

impl Default for Budget {
    fn default() -> Self {
        Budget::new(MAX_WORK, MAX_TIME)
    }
}

impl Budget {
    /// A budget of `limit` units of work and `time_limit` of wall-clock time, from now.
    pub(crate) fn new(limit: u64, time_limit: Duration) -> Self {
        Budget {
            work: 0,
            limit,
            started: Instant::now(),
            time_limit,
        }
    }

    /// Counts `units` of work; an error once either limit is passed.
    pub(crate) fn charge(&mut self, units: u64) -> Result<(), AlgebraError> {
        self.work = self.work.saturating_add(units);
        if self.work > self.limit {
            return Err(AlgebraError::TooMuchWork(self.limit));
        }
        if self.started.elapsed() > self.time_limit {
            return Err(AlgebraError::TooSlow(self.time_limit));
        }
        Ok(())
    }

    /// Units of work counted so far.
    pub(crate) fn work(&self) -> u64 {
        self.work
    }
}

/// Symbol table, atom interner and derivative caches: everything a derivation shares.
pub struct Algebra {
    max_terms: usize,
    budget: Budget,
    symbols: Vec<Symbol>,
    atoms: IndexSet<Atom>,
    /// Nesting depth of each atom (1 for a symbol), by atom id.
    depths: Vec<u32>,
    /// `sin(u)` atom → `cos(u)` atom, for the `sin² = 1 − cos²` rewrite.
    sin_to_cos: HashMap<AtomId, AtomId>,
    atom_derivatives: HashMap<(AtomId, SymId), Poly>,
}

impl Default for Algebra {
    fn default() -> Self {
        Self::with_budget(Budget::default())
    }
}

impl Algebra {
    /// An empty algebra with the default limits.
    pub(crate) fn new() -> Self {
        Self::default()
    }

    /// An empty algebra that stops when `budget` runs out.
    pub(crate) fn with_budget(budget: Budget) -> Self {
        Algebra {
            max_terms: MAX_TERMS,
            budget,
            symbols: Vec::new(),
            atoms: IndexSet::default(),
            depths: Vec::new(),
            sin_to_cos: HashMap::default(),
            atom_derivatives: HashMap::default(),
        }
    }

    /// The work budget so far, for later stages to go on charging their own work to.
    pub(crate) fn budget(&self) -> &Budget {
        &self.budget
    }

    /// Number of symbols; symbol ids are `0..symbol_count()` in creation order.
    pub(crate) fn symbol_count(&self) -> usize {
        self.symbols.len()
    }

    /// Adds a symbol and returns it as a polynomial and as an id.
    pub(crate) fn symbol(&mut self, name: &str, kind: SymKind) -> (SymId, Poly) {
        let id = SymId(self.symbols.len() as u32);
        self.symbols.push(Symbol {
            name: name.to_owned(),
            kind,
        });
        let atom = self.intern(Atom::Sym(id)).expect("a symbol has depth 1");
        (id, Poly::atom(atom))
    }

    /// The symbol behind `id`.
    pub(crate) fn sym(&self, id: SymId) -> &Symbol {
        &self.symbols[id.0 as usize]
    }

    /// The atom behind `id`.
    pub(crate) fn atom(&self, id: AtomId) -> &Atom {
        self.atoms
            .get_index(id.0 as usize)
            .expect("atom ids come from this algebra")
    }

    fn intern(&mut self, atom: Atom) -> Result<AtomId, AlgebraError> {
        if let Some(index) = self.atoms.get_index_of(&atom) {
            return Ok(AtomId(index as u32));
        }
        let depth = match &atom {
            Atom::Sym(_) => 1,
            Atom::Sin(u) | Atom::Cos(u) | Atom::Root(u, _) | Atom::Apply(_, u) => {
                1 + self.poly_depth(u)
            }
        };
        if depth > MAX_NESTING {
            return Err(AlgebraError::NestedTooDeep);
        }
        let (index, _) = self.atoms.insert_full(atom);
        self.depths.push(depth);
        Ok(AtomId(index as u32))
    }

    fn poly_depth(&self, p: &Poly) -> u32 {
        p.terms()
            .iter()
            .flat_map(|(m, _)| m.factors())
            .map(|&(a, _)| self.depths[a.0 as usize])
            .max()
            .unwrap_or(0)
    }

    /// `a + b`, counted as work.
    pub(crate) fn add(&mut self, a: &Poly, b: &Poly) -> Result<Poly, AlgebraError> {
        self.budget.charge(weight(a) + weight(b))?;
        let sum = a.add(b);
        if sum.len() > self.max_terms {
            return Err(AlgebraError::TooManyTerms(self.max_terms));
        }
        Ok(sum)
    }

    /// `a − b`, counted as work.
    pub(crate) fn sub(&mut self, a: &Poly, b: &Poly) -> Result<Poly, AlgebraError> {
        self.add(a, &b.scale(&-Coef::one()))
    }

    /// `a · b` in normal form.
    pub(crate) fn mul(&mut self, a: &Poly, b: &Poly) -> Result<Poly, AlgebraError> {
        // each term product costs about the size of the two terms
        let (na, nb) = (a.len() as u64, b.len() as u64);
        self.budget
            .charge(na.saturating_mul(weight(b)) + nb.saturating_mul(weight(a)))?;
        let mut acc: HashMap<Monomial, Coef> = HashMap::default();
        for (ma, ca) in a.terms() {
            for (mb, cb) in b.terms() {
                // every monomial stays within MAX_POWER, so one product cannot overflow i32
                let m = ma.mul(mb);
                if m.factors().iter().any(|&(_, e)| e.abs() > MAX_POWER) {
                    return Err(AlgebraError::ExponentTooLarge);
                }
                let c = ca * cb;
                if bits(&c).0.max(bits(&c).1) > MAX_COEFFICIENT_BITS {
                    return Err(AlgebraError::CoefficientTooLarge);
                }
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
    pub(crate) fn powi(&mut self, a: &Poly, n: i64) -> Result<Poly, AlgebraError> {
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
    pub(crate) fn recip(&mut self, a: &Poly) -> Result<Poly, AlgebraError> {
        if a.is_zero() {
            return Err(AlgebraError::DivisionByZero);
        }
        if let Some((m, c)) = a.single_term() {
            // A monomial inverts exactly: negate every exponent.
            let inv = m.pow(-1);
            let p = Poly::from_terms([(inv, Coef::ONE / c)]);
            return self.normalize(p);
        }
        // Pull out the rational content so `1/(2a + 2b)` and `1/(a + b)` share one atom.
        let (content, primitive) = a.primitive_part();
        let atom = self.intern(Atom::Root(primitive, 1))?;
        Ok(Poly::from_terms([(
            Monomial::from_pairs(vec![(atom, -1)]),
            Coef::ONE / content,
        )]))
    }

    /// `a^(p/q)` for a rational exponent.
    pub(crate) fn powr(&mut self, a: &Poly, exponent: &Coef) -> Result<Poly, AlgebraError> {
        let p = i64::try_from(exponent.numerator()).map_err(|_| AlgebraError::ExponentTooLarge)?;
        let q =
            i64::try_from(exponent.denominator()).map_err(|_| AlgebraError::ExponentTooLarge)?;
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
        let atom = self.intern(Atom::Root(a.clone(), q as u32))?;
        let p32 = p as i32;
        self.normalize(Poly::from_terms([(
            Monomial::from_pairs(vec![(atom, p32)]),
            Coef::one(),
        )]))
    }

    /// `sqrt(a)`.
    pub(crate) fn sqrt(&mut self, a: &Poly) -> Result<Poly, AlgebraError> {
        self.powr(a, &ratio(1, 2))
    }

    /// `sin(u)` in normal form.
    pub(crate) fn sin(&mut self, u: &Poly) -> Result<Poly, AlgebraError> {
        if u.is_zero() {
            return Ok(Poly::zero());
        }
        let (negative, arg) = canonical_sign(u);
        let (sin, _) = self.sin_cos_atoms(arg)?;
        let s = Poly::atom(sin);
        Ok(if negative { s.scale(&-Coef::one()) } else { s })
    }

    /// `cos(u)` in normal form.
    pub(crate) fn cos(&mut self, u: &Poly) -> Result<Poly, AlgebraError> {
        if u.is_zero() {
            return Ok(Poly::constant(Coef::one()));
        }
        let (_, arg) = canonical_sign(u);
        let (_, cos) = self.sin_cos_atoms(arg)?;
        Ok(Poly::atom(cos))
    }

    /// `f(u)` in normal form: odd functions take the sign out of their argument, `|u|` drops
    /// it, and a constant argument of `abs` or `sign` is evaluated exactly.
    pub(crate) fn apply(&mut self, f: Elementary, u: &Poly) -> Result<Poly, AlgebraError> {
        if let Some(c) = u.as_constant() {
            let positive = c.is_positive();
            match f {
                Elementary::Abs => return Ok(Poly::constant(c.abs())),
                Elementary::Sign => return Ok(Poly::constant(c.signum())),
                Elementary::Tanh if c.is_zero() => return Ok(Poly::zero()),
                Elementary::Exp if c.is_zero() => return Ok(Poly::constant(Coef::one())),
                Elementary::RootOfSquares if positive => return self.sqrt(u),
                Elementary::ReciprocalRootOfSquares if positive => {
                    return self.powr(u, &ratio(-1, 2));
                }
                Elementary::RootOfSquares | Elementary::ReciprocalRootOfSquares => {
                    return Ok(Poly::zero());
                }
                _ => {}
            }
            // a constant stays exact, but its value must exist in f64 where it is printed
            let value = f.eval(c.to_f64().value());
            if !value.is_finite() {
                return Err(AlgebraError::NotFinite(format!("{}({c})", f.name())));
            }
        }
        let (negative, arg) = match f {
            // not odd or even: the sign of the argument stays inside
            Elementary::Exp | Elementary::RootOfSquares | Elementary::ReciprocalRootOfSquares => {
                (false, u.clone())
            }
            _ => canonical_sign(u),
        };
        let atom = Poly::atom(self.intern(Atom::Apply(f, arg))?);
        let odd = matches!(f, Elementary::Tanh | Elementary::Sign);
        Ok(if negative && odd {
            atom.scale(&-Coef::one())
        } else {
            atom
        })
    }

    fn sin_cos_atoms(&mut self, arg: Poly) -> Result<(AtomId, AtomId), AlgebraError> {
        let sin = self.intern(Atom::Sin(arg.clone()))?;
        let cos = self.intern(Atom::Cos(arg))?;
        self.sin_to_cos.insert(sin, cos);
        Ok((sin, cos))
    }

    /// Every (sin u, cos u) atom pair, in creation order.
    pub(crate) fn trig_pairs(&self) -> Vec<(AtomId, AtomId)> {
        let mut pairs: Vec<(AtomId, AtomId)> =
            self.sin_to_cos.iter().map(|(&s, &c)| (s, c)).collect();
        pairs.sort();
        pairs
    }

    /// `p` with every `cos^e u` (e ≥ 2) written as `cos^(e mod 2) u · (1 − sin² u)^(e div 2)`:
    /// the same value in the other trigonometric basis, outside the normal form. The
    /// simplify stage keeps whichever basis has fewer terms.
    pub(crate) fn cos_squares_to_sin(p: &Poly, sin: AtomId, cos: AtomId) -> Poly {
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
                binomial = binomial * Coef::from(k - j) / Coef::from(j + 1);
            }
        }
        Poly::from_terms(terms)
    }

    fn needs_reduction(&self, m: &Monomial) -> bool {
        m.factors().iter().any(|&(a, e)| match self.atom(a) {
            Atom::Sin(_) => e >= 2,
            Atom::Root(_, n) => e >= *n as i32,
            Atom::Apply(Elementary::Abs, _) => e >= 2,
            _ => false,
        })
    }

    /// Rewrites `sin^k` (k ≥ 2), `root(u, n)^k` (k ≥ n) and `|u|^k` (k ≥ 2) in one monomial.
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
                Atom::Apply(Elementary::Abs, u) if e >= 2 => {
                    // |u|² = u² everywhere
                    let f = self.powi(&u, 2 * (e / 2) as i64)?;
                    extra = self.mul(&extra, &f)?;
                    if e % 2 == 1 {
                        kept.push((a, 1));
                    }
                }
                _ => kept.push((a, e)),
            }
        }
        let rest = Poly::from_terms([(Monomial::from_pairs(kept), Coef::one())]);
        self.mul(&rest, &extra)
    }

    /// Brings a polynomial built from raw monomials into normal form.
    pub(crate) fn normalize(&mut self, p: Poly) -> Result<Poly, AlgebraError> {
        self.mul(&p, &Poly::constant(Coef::one()))
    }

    /// ∂p/∂s.
    pub(crate) fn diff(&mut self, p: &Poly, s: SymId) -> Result<Poly, AlgebraError> {
        let mut result = Poly::zero();
        for (m, c) in p.terms() {
            for (index, &(a, e)) in m.factors().iter().enumerate() {
                let da = self.diff_atom(a, s)?;
                if da.is_zero() {
                    continue;
                }
                let rest = m.with_exponent_at(index, e - 1);
                let term = Poly::from_terms([(rest, c * Coef::from(e))]);
                let product = self.mul(&term, &da)?;
                result = self.add(&result, &product)?;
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
                let sin = self.sin(&u)?;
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
                        ratio(1, n as u64),
                    )]);
                    let own = self.normalize(own)?;
                    self.mul(&own, &du)?
                }
            }
            Atom::Apply(f, u) => {
                let du = self.diff(&u, s)?;
                if du.is_zero() {
                    Poly::zero()
                } else {
                    let outer = match f {
                        Elementary::Tanh => {
                            let t = Poly::atom(a);
                            let square = self.mul(&t, &t)?;
                            self.sub(&Poly::constant(Coef::one()), &square)?
                        }
                        Elementary::Exp => Poly::atom(a),
                        Elementary::Abs => self.apply(Elementary::Sign, &u)?,
                        Elementary::Sign => Poly::zero(),
                        Elementary::RootOfSquares => self
                            .apply(Elementary::ReciprocalRootOfSquares, &u)?
                            .scale(&ratio(1, 2)),
                        Elementary::ReciprocalRootOfSquares => {
                            let r = Poly::atom(a);
                            let r2 = self.mul(&r, &r)?;
                            self.mul(&r2, &r)?.scale(&ratio(-1, 2))
                        }
                    };
                    self.mul(&outer, &du)?
                }
            }
        };
        self.atom_derivatives.insert((a, s), d.clone());
        Ok(d)
    }

    /// Whether any atom of `p` (recursively, through arguments) is one of `syms`.
    pub(crate) fn depends_on(&self, p: &Poly, syms: &dyn Fn(SymId) -> bool) -> bool {
        p.terms().iter().any(|(m, _)| {
            m.factors()
                .iter()
                .any(|&(a, _)| self.atom_depends_on(a, syms))
        })
    }

    fn atom_depends_on(&self, a: AtomId, syms: &dyn Fn(SymId) -> bool) -> bool {
        match self.atom(a) {
            Atom::Sym(id) => syms(*id),
            Atom::Sin(u) | Atom::Cos(u) | Atom::Root(u, _) | Atom::Apply(_, u) => {
                self.depends_on(u, syms)
            }
        }
    }

    /// Whether `p` has an atom other than a plain symbol that depends on one of `syms`
    /// (e.g. a velocity inside `sin`).
    pub(crate) fn has_nonpolynomial_dependence(
        &self,
        p: &Poly,
        syms: &dyn Fn(SymId) -> bool,
    ) -> bool {
        p.terms().iter().any(|(m, _)| {
            m.factors().iter().any(|&(a, _)| {
                !matches!(self.atom(a), Atom::Sym(_)) && self.atom_depends_on(a, syms)
            })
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
            Atom::Apply(f, u) => format!("{}({})", f.name(), self.display(u)),
        }
    }
}

/// Evaluates polynomials of one algebra in `f64` at one point, each atom once.
pub struct Evaluator<'a> {
    alg: &'a Algebra,
    symbols: Vec<f64>,
    atoms: HashMap<AtomId, f64>,
}

impl<'a> Evaluator<'a> {
    /// An evaluator at the point where symbol `i` has the value `symbols[i]`.
    pub(crate) fn new(alg: &'a Algebra, symbols: Vec<f64>) -> Self {
        Evaluator {
            alg,
            symbols,
            atoms: HashMap::default(),
        }
    }

    /// The value of `p`.
    pub(crate) fn poly(&mut self, p: &Poly) -> f64 {
        let mut sum = 0.0;
        for (m, c) in p.terms() {
            let mut term = c.to_f64().value();
            for &(a, e) in m.factors() {
                term *= self.atom(a).powi(e);
            }
            sum += term;
        }
        sum
    }

    fn atom(&mut self, a: AtomId) -> f64 {
        if let Some(&v) = self.atoms.get(&a) {
            return v;
        }
        let v = match self.alg.atom(a) {
            Atom::Sym(s) => self.symbols.get(s.0 as usize).copied().unwrap_or(f64::NAN),
            Atom::Sin(u) => self.poly(u).sin(),
            Atom::Cos(u) => self.poly(u).cos(),
            Atom::Root(u, 1) => self.poly(u),
            Atom::Root(u, 2) => self.poly(u).sqrt(),
            Atom::Root(u, n) => self.poly(u).powf(1.0 / f64::from(*n)),
            Atom::Apply(f, u) => f.eval(self.poly(u)),
        };
        self.atoms.insert(a, v);
        v
    }
}

/// ∫ p ds over [lo, hi] for `p` polynomial in the symbol `s` (non-negative integer powers,
/// `s` nowhere else). `Err(None)` when `p` is not polynomial in `s`.
pub(crate) fn integrate_polynomial(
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
        let antiderivative = alg.sub(&upper, &lower)?.scale(&ratio(1, k as u64 + 1));
        let term = Poly::from_terms([(rest, c.clone())]);
        let product = alg.mul(&term, &antiderivative)?;
        result = alg.add(&result, &product)?;
    }
    Ok(result)
}

/// The size of `p` as work: per term, its factors, and its coefficient's bits squared over
/// 64 (exact products reduce by a binary gcd, which shifts every word once per bit).
fn weight(p: &Poly) -> u64 {
    p.terms()
        .iter()
        .map(|(m, c)| {
            let bits = bits(c).0 + bits(c).1;
            1 + m.factors().len() as u64 + bits * bits / 64
        })
        .sum()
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
