//! Simplify stage: derived polynomials → one straight-line program per generated function.
//!
//! In: a [`Derived`] model. Out: [`Programs`], one [`Program`] per row of
//! [`FUNCTIONS`]: a hash-consed DAG of arithmetic nodes (each distinct subexpression, sin,
//! cos and reciprocal is one node) and a list of outputs pointing into it; or an error
//! when a constant has no finite `f64` value or the work budget runs out. What depends on
//! the parameters alone (derived parameters and every product or sum of parameters a
//! function uses) is hoisted into one more program, run once per parameter set when the
//! parameters are built; the functions read its results.
//!
//! Each polynomial is factored before it becomes nodes: its rational content and the
//! common monomial of all its terms are pulled out, then the atom that occurs in most
//! terms is factored out recursively (a multivariate Horner scheme). Identical
//! subexpressions across all outputs of one program collapse to one node.

use crate::derive::Derived;
use crate::functions::{FUNCTIONS, Function, Quantity, Shape};
use crate::symbolic::{
    Algebra, AlgebraError, Atom, AtomId, Budget, Coef, Elementary, Monomial, Poly, SymKind,
};
type IndexSet<T> = indexmap::IndexSet<T, rustc_hash::FxBuildHasher>;
use num_traits::{One, Signed, Zero};
// Fx is several times faster than the default SipHash on the small keys the derivation
// hashes, and nothing here depends on iteration order
use rustc_hash::FxHashMap as HashMap;

/// A non-negative constant of a program: exact, with the `f64` it is printed as, which is
/// finite and either zero or normal by construction (so printing it cannot fail).
#[derive(Clone, Debug)]
pub struct Constant {
    exact: Coef,
    value: f64,
}

impl Constant {
    /// `c` as a constant, when its `f64` value is zero or a finite normal number.
    pub(crate) fn new(c: &Coef) -> Option<Constant> {
        let value = c.to_f64().value();
        let normal = value.is_finite() && value.abs() >= f64::MIN_POSITIVE;
        (c.is_zero() || normal).then(|| Constant {
            exact: c.clone(),
            value: if c.is_zero() { 0.0 } else { value },
        })
    }

    /// The exact value.
    pub(crate) fn exact(&self) -> &Coef {
        &self.exact
    }

    /// The `f64` value.
    pub(crate) fn value(&self) -> f64 {
        self.value
    }

    /// Whether it is exactly 1.
    pub(crate) fn is_one(&self) -> bool {
        self.exact.is_one()
    }
}

impl PartialEq for Constant {
    fn eq(&self, other: &Self) -> bool {
        self.exact == other.exact
    }
}

impl Eq for Constant {}

impl std::hash::Hash for Constant {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        self.exact.hash(state);
    }
}

/// Why a model's programs could not be built.
#[derive(Clone, Debug, PartialEq)]
pub struct LoweringError {
    /// The quantity being lowered.
    pub quantity: Quantity,
    /// What went wrong.
    pub kind: LoweringErrorKind,
}

/// What went wrong in lowering.
#[derive(Clone, Debug, PartialEq)]
pub enum LoweringErrorKind {
    /// A constant outside the range of `f64`.
    ConstantOutOfRange {
        /// Its value in scientific notation, e.g. `3.0e308`.
        value: String,
    },
    /// The work budget ran out.
    Budget(AlgebraError),
}

impl std::fmt::Display for LoweringError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let q = self.quantity.symbol();
        match &self.kind {
            LoweringErrorKind::ConstantOutOfRange { value } => write!(
                f,
                "{q} has the constant {value}, which no f64 can hold (f64 reaches from about 2.2e-308 to 1.8e308)"
            ),
            LoweringErrorKind::Budget(e) => write!(f, "simplifying {q} stopped: {e}"),
        }
    }
}

/// Whether `p` holds, in a coefficient or inside a function's argument, a constant that no
/// `f64` can hold: how a diagnostic finds which force of a model a lowering error is in.
pub(crate) fn has_constant_out_of_range(alg: &Algebra, p: &Poly) -> bool {
    p.terms().iter().any(|(m, c)| {
        Constant::new(c).is_none()
            || m.factors().iter().any(|&(a, _)| match alg.atom(a) {
                Atom::Sym(_) => false,
                Atom::Sin(u) | Atom::Cos(u) | Atom::Root(u, _) | Atom::Apply(_, u) => {
                    has_constant_out_of_range(alg, u)
                }
            })
    })
}

/// A nonzero rational in scientific notation with two significant digits, e.g. `3.0e308`.
fn scientific(c: &Coef) -> String {
    use dashu_base::UnsignedAbs;
    let digits = |n: &dashu_int::UBig| n.to_string().len() as i64;
    let mut exponent = digits(&c.numerator().unsigned_abs()) - digits(c.denominator());
    let ten = Coef::from(10);
    let scale = num_traits::pow(ten, exponent.unsigned_abs() as usize);
    let scaled = if exponent >= 0 { c / scale } else { c * scale };
    let mut mantissa = scaled.abs().to_f64().value();
    if mantissa < 1.0 {
        mantissa *= 10.0;
        exponent -= 1;
    }
    format!("{mantissa:.1}e{exponent}")
}

/// One program per generated function, in [`FUNCTIONS`] order, and the program of what
/// they use of the parameters alone.
pub struct Programs {
    programs: Vec<Program>,
    /// The equations of motion as formulas, for the generated module's documentation.
    pub(crate) equations: Vec<Equation>,
    /// Output k (row k of output 0) is [`Input::Hoisted`]`(k)`; it reads only parameters.
    pub(crate) parameters: Program,
    work: u64,
}

impl Programs {
    /// Units of work the derivation and the simplification took together.
    pub(crate) fn work(&self) -> u64 {
        self.work
    }

    /// The program of `function`, with it.
    pub(crate) fn iter(&self) -> impl Iterator<Item = (&'static Function, &Program)> {
        FUNCTIONS.iter().zip(&self.programs)
    }

    /// The program of the function called `name`.
    pub(crate) fn get(&self, name: &str) -> Option<&Program> {
        self.iter().find(|(f, _)| f.name == name).map(|(_, p)| p)
    }
}

/// Builds the program of every generated function of `derived`.
pub fn simplify(derived: &Derived) -> Result<Programs, LoweringError> {
    let mut budget = derived.algebra.budget().clone();
    let mut memo = Memo::default();
    let programs: Vec<Program> = FUNCTIONS
        .iter()
        .map(|function| function_program(derived, function, &mut budget, &mut memo))
        .collect::<Result<_, _>>()?;
    let (programs, parameters) = hoist_parameters(programs);
    Ok(Programs {
        programs,
        equations: equations(derived),
        parameters,
        work: budget.work(),
    })
}

/// One quantity of the equations of motion, entry by entry, as formulas in the model's names.
pub(crate) struct Equation {
    /// What it is, e.g. "M (symmetric: the upper triangle)".
    pub(crate) heading: &'static str,
    /// Its nonzero entries: (`M[0][1]`, the formula).
    pub(crate) entries: Vec<(String, String)>,
}

/// M, C q̇, G, B and τ as the derivation gives them, before any factoring: what a reviewer
/// checks against the model file and the paper.
fn equations(derived: &Derived) -> Vec<Equation> {
    let alg = &derived.algebra;
    let n = derived.coordinates();
    let vector = |v: &[Poly], name: &str| -> Vec<(String, String)> {
        v.iter()
            .enumerate()
            .filter(|(_, p)| !p.is_zero())
            .map(|(i, p)| (format!("{name}[{i}]"), alg.display(p)))
            .collect()
    };
    let mut mass = Vec::new();
    for i in 0..n {
        for j in i..n {
            let p = &derived.mass_matrix[i][j];
            if !p.is_zero() {
                mass.push((format!("M[{i}][{j}]"), alg.display(p)));
            }
        }
    }
    let mut out = vec![
        Equation {
            heading: "M, the mass matrix (symmetric: its upper triangle)",
            entries: mass,
        },
        Equation {
            heading: "C q̇, the Coriolis and centrifugal forces (C from Christoffel symbols)",
            entries: vector(&derived.coriolis_force, "Cqd"),
        },
        Equation {
            heading: "G = ∂V/∂q, the gravity vector",
            entries: vector(&derived.gravity_vector, "G"),
        },
    ];
    if derived.inputs > 0 {
        let mut input = Vec::new();
        for i in 0..n {
            for k in 0..derived.inputs {
                let p = &derived.input_matrix[i][k];
                if !p.is_zero() {
                    input.push((format!("B[{i}][{k}]"), alg.display(p)));
                }
            }
        }
        out.push(Equation {
            heading: "B, the input map (row: coordinate, column: input)",
            entries: input,
        });
    }
    if derived.generalized_forces.iter().any(|p| !p.is_zero()) {
        out.push(Equation {
            heading: "τ = B u + Q − ∂D/∂q̇, the generalized forces",
            entries: vector(&derived.generalized_forces, "tau"),
        });
    }
    out
}

/// Moves what every program computes from the parameters alone into one shared program:
/// each largest such subexpression (one that something depending on the state uses, or
/// an output) becomes an [`Input::Hoisted`] of the programs, and an output of the shared
/// program, once however many functions use it. A lone parameter, number or π is not
/// worth a field and stays.
fn hoist_parameters(programs: Vec<Program>) -> (Vec<Program>, Program) {
    let mut shared = Program::default();
    let mut index_of: HashMap<NodeId, usize> = HashMap::default();
    let programs = programs
        .into_iter()
        .map(|program| {
            let constant = program.parameters_only();
            let live = program.live_nodes();
            let mut hoisted = vec![false; program.nodes.len()];
            let trivial = |id: NodeId| match program.node(id) {
                Node::Num(_) | Node::Input(_) => true,
                Node::Neg(x) => matches!(program.node(*x), Node::Num(_) | Node::Input(_)),
                _ => false,
            };
            for &id in &live {
                if constant[id.0 as usize] {
                    continue;
                }
                for child in children(program.node(id)) {
                    hoisted[child.0 as usize] = constant[child.0 as usize] && !trivial(child);
                }
            }
            for o in &program.outputs {
                if let Some(v) = o.value {
                    hoisted[v.0 as usize] |= constant[v.0 as usize] && !trivial(v);
                }
            }
            let mut copied = HashMap::default();
            let mut nodes: Vec<Node> = program.nodes.iter().cloned().collect();
            for id in live {
                if !hoisted[id.0 as usize] {
                    continue;
                }
                let at = copy_into(&program, id, &mut shared, &mut copied);
                let next = index_of.len();
                let k = *index_of.entry(at).or_insert(next);
                if k == next {
                    shared.outputs.push(Output {
                        output: 0,
                        row: k,
                        col: 0,
                        value: Some(at),
                    });
                }
                nodes[id.0 as usize] = Node::Input(Input::Hoisted(k));
            }
            rebuild(&nodes, &program.outputs)
        })
        .collect();
    (programs, shared)
}

/// Node `id` of `from` and everything it reads, interned into `to`; `copied` remembers
/// what was copied before.
fn copy_into(
    from: &Program,
    id: NodeId,
    to: &mut Program,
    copied: &mut HashMap<NodeId, NodeId>,
) -> NodeId {
    if let Some(&at) = copied.get(&id) {
        return at;
    }
    // as deep as the longest chain of parameters, so it grows the stack like `rebuild`
    let node = stacker::maybe_grow(64 * 1024, 1024 * 1024, || {
        with_children(from.node(id).clone(), |x| copy_into(from, x, to, copied))
    });
    let (i, _) = to.nodes.insert_full(node);
    let at = NodeId(i as u32);
    copied.insert(id, at);
    at
}

/// The program of one function. C comes two ways, from its expanded entries or from the
/// distinct Christoffel symbols combined with q̇, and the cheaper program is kept.
fn function_program(
    derived: &Derived,
    function: &Function,
    budget: &mut Budget,
    memo: &mut Memo,
) -> Result<Program, LoweringError> {
    let expanded = lower_function(derived, function, false, budget, memo)?;
    let coriolis = [Quantity::CoriolisMatrix, Quantity::CoriolisForce];
    if !function.outputs.iter().any(|q| coriolis.contains(q)) {
        return Ok(expanded);
    }
    let by_christoffel = lower_function(derived, function, true, budget, memo)?;
    Ok(
        if by_christoffel.op_counts().total() < expanded.op_counts().total() {
            by_christoffel
        } else {
            expanded
        },
    )
}

fn lower_function(
    derived: &Derived,
    function: &Function,
    by_christoffel: bool,
    budget: &mut Budget,
    memo: &mut Memo,
) -> Result<Program, LoweringError> {
    let n = derived.coordinates();
    let mut l = Lowering::new(derived, memo);
    for (output, &quantity) in function.outputs.iter().enumerate() {
        l.quantity = quantity;
        if quantity == Quantity::CoriolisMatrix && by_christoffel {
            l.christoffel_outputs(output, &derived.christoffel, &derived.velocities);
            continue;
        }
        if quantity == Quantity::CoriolisForce && by_christoffel {
            l.christoffel_force_outputs(output, &derived.christoffel, &derived.velocities);
            continue;
        }
        let entries: Vec<(usize, usize)> = match quantity.shape() {
            Shape::Scalar => vec![(0, 0)],
            Shape::Vector => (0..n).map(|i| (i, 0)).collect(),
            Shape::Square => (0..n).flat_map(|i| (0..n).map(move |j| (i, j))).collect(),
            Shape::Symmetric => (0..n).flat_map(|i| (i..n).map(move |j| (i, j))).collect(),
            Shape::InputColumns => (0..n)
                .flat_map(|i| (0..derived.inputs).map(move |j| (i, j)))
                .collect(),
            Shape::Points => (0..derived.visual_points())
                .flat_map(|j| (0..3).map(move |i| (i, j)))
                .collect(),
        };
        for (row, col) in entries {
            l.output(output, row, col, derived.entry(quantity, row, col));
        }
    }
    l.finish(budget)
}

/// Index of a node in a [`Program`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct NodeId(pub u32);

/// A value read from the function's arguments.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Input {
    /// `q[i]`
    Coordinate(usize),
    /// `qd[i]`
    Velocity(usize),
    /// `qdd[i]`
    Acceleration(usize),
    /// `params.<name>`
    Parameter(usize),
    /// `u[k]`, input k
    Control(usize),
    /// π
    Pi,
    /// Output k of the parameters' program (`Programs::parameters`), computed once when
    /// the parameters are built.
    Hoisted(usize),
}

/// One arithmetic operation.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Node {
    /// A non-negative rational constant.
    Num(Constant),
    /// Derived parameter `k` (numbered after the base parameters), of the value `x`.
    Derived(usize, NodeId),
    /// An argument.
    Input(Input),
    /// `sin(x)`
    Sin(NodeId),
    /// `cos(x)`
    Cos(NodeId),
    /// `sqrt(x)`
    Sqrt(NodeId),
    /// `x^(1/n)`, n ≥ 3
    Root(NodeId, u32),
    /// `f(x)`: tanh, exp, abs or sign
    Apply(Elementary, NodeId),
    /// `1/x`
    Recip(NodeId),
    /// `x^k`, k ≥ 2
    Pow(NodeId, u32),
    /// Product of two or more factors, sorted.
    Mul(Vec<NodeId>),
    /// Signed sum of two or more terms (`true` = subtracted).
    Sum(Vec<(bool, NodeId)>),
    /// `-x`
    Neg(NodeId),
}

/// A named result of a program.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Output {
    /// Which result of the function (an index into [`Function::outputs`]).
    pub output: usize,
    /// Row (0 for scalars and vectors' only column).
    pub row: usize,
    /// Column.
    pub col: usize,
    /// The value; `None` when it is identically zero.
    pub value: Option<NodeId>,
}

/// A straight-line program: nodes in dependency order and the outputs.
#[derive(Clone, Debug, Default)]
pub struct Program {
    nodes: IndexSet<Node>,
    /// The results.
    pub outputs: Vec<Output>,
}

impl Program {
    /// The node behind `id`.
    pub(crate) fn node(&self, id: NodeId) -> &Node {
        self.nodes
            .get_index(id.0 as usize)
            .expect("node ids come from this program")
    }

    /// Ids of the nodes the outputs need, in dependency order.
    pub(crate) fn live_nodes(&self) -> Vec<NodeId> {
        let mut live = vec![false; self.nodes.len()];
        let mut stack: Vec<NodeId> = self.outputs.iter().filter_map(|o| o.value).collect();
        while let Some(id) = stack.pop() {
            if std::mem::replace(&mut live[id.0 as usize], true) {
                continue;
            }
            stack.extend(children(self.node(id)));
        }
        (0..self.nodes.len() as u32)
            .map(NodeId)
            .filter(|id| live[id.0 as usize])
            .collect()
    }

    /// For each node, whether it reads nothing but parameters and constants: no coordinate,
    /// velocity, acceleration or input, directly or through its children.
    pub(crate) fn parameters_only(&self) -> Vec<bool> {
        let mut only = vec![false; self.nodes.len()];
        for (i, node) in self.nodes.iter().enumerate() {
            only[i] = match node {
                Node::Num(_) => true,
                Node::Input(input) => {
                    matches!(input, Input::Parameter(_) | Input::Pi | Input::Hoisted(_))
                }
                other => children(other).iter().all(|c| only[c.0 as usize]),
            };
        }
        only
    }

    /// For each node, whether it reads an acceleration, directly or through its children
    /// (which come before it: programs are in dependency order).
    pub(crate) fn reads_accelerations(&self) -> Vec<bool> {
        let mut reads = vec![false; self.nodes.len()];
        for (i, node) in self.nodes.iter().enumerate() {
            reads[i] = matches!(node, Node::Input(Input::Acceleration(_)))
                || children(node).iter().any(|c| reads[c.0 as usize]);
        }
        reads
    }

    /// Number of times each node is used by another live node or an output.
    pub(crate) fn use_counts(&self) -> Vec<u32> {
        let mut counts = vec![0u32; self.nodes.len()];
        for id in self.live_nodes() {
            for c in children(self.node(id)) {
                counts[c.0 as usize] += 1;
            }
        }
        for o in &self.outputs {
            if let Some(v) = o.value {
                counts[v.0 as usize] += 1;
            }
        }
        counts
    }

    /// Arithmetic operations the program performs, by kind.
    pub(crate) fn op_counts(&self) -> OpCounts {
        let mut ops = OpCounts::default();
        for id in self.live_nodes() {
            match self.node(id) {
                Node::Num(_) | Node::Input(_) | Node::Derived(..) => {}
                Node::Sin(_) | Node::Cos(_) => ops.trig += 1,
                Node::Sqrt(_) | Node::Root(..) | Node::Apply(..) => ops.roots += 1,
                Node::Recip(_) => ops.divisions += 1,
                Node::Pow(_, k) => ops.multiplications += *k as usize - 1,
                Node::Mul(f) => ops.multiplications += f.len() - 1,
                Node::Sum(t) => ops.additions += t.len() - 1,
                Node::Neg(_) => ops.additions += 1,
            }
        }
        ops
    }
}

/// Operation counts of a program.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OpCounts {
    /// Additions, subtractions and negations.
    pub additions: usize,
    /// Multiplications.
    pub multiplications: usize,
    /// Divisions (reciprocals).
    pub divisions: usize,
    /// sin and cos evaluations (a sin/cos pair of one angle counts twice).
    pub trig: usize,
    /// Square and higher roots, and tanh, exp, abs and sign.
    pub roots: usize,
}

impl OpCounts {
    /// All operations.
    pub fn total(&self) -> usize {
        self.additions + self.multiplications + self.divisions + self.trig + self.roots
    }
}

fn children_mut(n: &mut Node) -> Vec<&mut NodeId> {
    match n {
        Node::Num(_) | Node::Input(_) => Vec::new(),
        Node::Derived(_, a)
        | Node::Sin(a)
        | Node::Cos(a)
        | Node::Sqrt(a)
        | Node::Root(a, _)
        | Node::Apply(_, a)
        | Node::Recip(a)
        | Node::Pow(a, _)
        | Node::Neg(a) => vec![a],
        Node::Mul(f) => f.iter_mut().collect(),
        Node::Sum(t) => t.iter_mut().map(|(_, id)| id).collect(),
    }
}

fn children(n: &Node) -> Vec<NodeId> {
    match n {
        Node::Num(_) | Node::Input(_) => Vec::new(),
        Node::Derived(_, a)
        | Node::Sin(a)
        | Node::Cos(a)
        | Node::Sqrt(a)
        | Node::Root(a, _)
        | Node::Apply(_, a)
        | Node::Recip(a)
        | Node::Pow(a, _)
        | Node::Neg(a) => vec![*a],
        Node::Mul(f) => f.clone(),
        Node::Sum(t) => t.iter().map(|&(_, id)| id).collect(),
    }
}

/// Builds a program from polynomials of one algebra.
/// One step of lowering a polynomial, as [`Lowering`] took it: what replaying it in another
/// program must do, in order, to build there exactly what lowering the polynomial would.
#[derive(Clone, Debug)]
enum Step {
    /// A constant ([`Lowering::num`]).
    Num(Coef),
    /// An atom ([`Lowering::atom`]), which lowers its argument where the program lacks it.
    Atom(AtomId),
    /// A node, its children the results of earlier steps.
    Intern(Node),
    /// Work charged to the budget.
    Work(u64),
}

/// How lowering one polynomial went: its steps and the step whose node is the result.
#[derive(Clone, Debug)]
struct Recording {
    steps: Vec<Step>,
    result: usize,
}

/// The lowerings of the polynomials lowered so far, for every function of a model: M, G and
/// the rest are outputs of several functions, each its own program, and lowering one again
/// (finding the trigonometric form with fewest terms, the content, the common factors, the
/// Horner factoring) costs far more than replaying the nodes it made.
#[derive(Default)]
pub(crate) struct Memo {
    recordings: HashMap<Poly, Option<Recording>>,
}

/// A recording being made: the steps so far, and which step made each node of the program.
struct Recorder {
    steps: Vec<Step>,
    made_by: HashMap<NodeId, usize>,
    /// Set when a node is built from one no step made (inside an atom's own lowering): the
    /// recording could not be replayed and is dropped.
    broken: bool,
    /// Above 0 inside a step that replays as one call (an atom, a constant).
    inside: u32,
}

impl Recorder {
    fn step(&mut self, step: Step, result: NodeId) {
        if self.inside == 0 {
            self.made_by.entry(result).or_insert(self.steps.len());
            self.steps.push(step);
        }
    }
}

struct Lowering<'a> {
    memo: &'a mut Memo,
    recorder: Option<Recorder>,
    alg: &'a Algebra,
    base_parameters: usize,
    derived_parameters: &'a [Poly],
    program: Program,
    atoms: HashMap<AtomId, NodeId>,
    /// What is being lowered, for errors.
    quantity: Quantity,
    /// The first constant beyond `f64`, and the quantity it is in.
    out_of_range: Option<(Quantity, String)>,
    /// Terms factored so far, charged to the budget when the program is finished.
    work: u64,
    /// The algebra's (sin u, cos u) pairs, read once.
    trig_pairs: Vec<(AtomId, AtomId)>,
}

impl<'a> Lowering<'a> {
    fn new(derived: &'a Derived, memo: &'a mut Memo) -> Self {
        Lowering {
            memo,
            recorder: None,
            alg: &derived.algebra,
            base_parameters: derived.base_parameters,
            derived_parameters: &derived.derived_parameters,
            program: Program::default(),
            atoms: HashMap::default(),
            quantity: Quantity::KineticEnergy,
            out_of_range: None,
            work: 0,
            trig_pairs: derived.algebra.trig_pairs(),
        }
    }

    /// Adds an output at (`row`, `col`) of result `output`.
    fn output(&mut self, output: usize, row: usize, col: usize, p: &Poly) {
        let value = (!p.is_zero()).then(|| self.lower_remembered(p));
        self.program.outputs.push(Output {
            output,
            row,
            col,
            value,
        });
    }

    /// Adds C_ij = Σ_k Γ_ijk q̇_k as output (`block`, i, j) for every i, j, lowering each
    /// distinct Christoffel symbol once (Γ_ijk = Γ_ikj) and combining at node level.
    fn christoffel_outputs(
        &mut self,
        output: usize,
        christoffel: &[Vec<Vec<Poly>>],
        velocities: &[AtomId],
    ) {
        for (i, row) in christoffel.iter().enumerate() {
            for (j, symbols) in row.iter().enumerate() {
                let mut terms = Vec::new();
                for (k, gamma) in symbols.iter().enumerate() {
                    if gamma.is_zero() {
                        continue;
                    }
                    let g = self.lower_remembered(gamma);
                    let v = self.atom(velocities[k]);
                    terms.push((false, self.mul(vec![g, v])));
                }
                let value = (!terms.is_empty()).then(|| self.sum(terms));
                self.program.outputs.push(Output {
                    output,
                    row: i,
                    col: j,
                    value,
                });
            }
        }
    }

    /// Adds (C q̇)_i = Σ_j Γ_ijj q̇_j² + 2 Σ_{j<k} Γ_ijk q̇_j q̇_k as output (`output`, i),
    /// lowering each distinct Christoffel symbol once.
    fn christoffel_force_outputs(
        &mut self,
        output: usize,
        christoffel: &[Vec<Vec<Poly>>],
        velocities: &[AtomId],
    ) {
        let two = Coef::from(2);
        for (i, row) in christoffel.iter().enumerate() {
            let mut terms = Vec::new();
            for (j, symbols) in row.iter().enumerate() {
                for (k, gamma) in symbols.iter().enumerate().skip(j) {
                    if gamma.is_zero() {
                        continue;
                    }
                    let g = self.lower_remembered(gamma);
                    let (vj, vk) = (self.atom(velocities[j]), self.atom(velocities[k]));
                    let term = self.mul(vec![g, vj, vk]);
                    let term = if j == k { term } else { self.scale(&two, term) };
                    terms.push((false, term));
                }
            }
            let value = (!terms.is_empty()).then(|| self.sum(terms));
            self.program.outputs.push(Output {
                output,
                row: i,
                col: 0,
                value,
            });
        }
    }

    /// The finished program, with products and sums that share two operands across
    /// nodes rewritten to share them (see [`share_pairs`]).
    fn finish(self, budget: &mut Budget) -> Result<Program, LoweringError> {
        let quantity = self.quantity;
        let over_budget = |e| LoweringError {
            quantity,
            kind: LoweringErrorKind::Budget(e),
        };
        budget.charge(self.work).map_err(over_budget)?;
        if let Some((quantity, value)) = self.out_of_range {
            return Err(LoweringError {
                quantity,
                kind: LoweringErrorKind::ConstantOutOfRange { value },
            });
        }
        share_pairs(self.program, budget).map_err(over_budget)
    }

    fn intern(&mut self, n: Node) -> NodeId {
        let step = self.recorder.as_mut().filter(|r| r.inside == 0).map(|r| {
            let mut local = n.clone();
            for child in children_mut(&mut local) {
                match r.made_by.get(child) {
                    Some(&k) => *child = NodeId(k as u32),
                    None => r.broken = true,
                }
            }
            local
        });
        let (i, _) = self.program.nodes.insert_full(n);
        let id = NodeId(i as u32);
        if let (Some(local), Some(r)) = (step, self.recorder.as_mut()) {
            r.step(Step::Intern(local), id);
        }
        id
    }

    /// `p` lowered, or its lowering replayed when some function lowered it before.
    fn lower_remembered(&mut self, p: &Poly) -> NodeId {
        if let Some(Some(recording)) = self.memo.recordings.get(p) {
            let recording = recording.clone();
            return self.replay(&recording);
        }
        self.recorder = Some(Recorder {
            steps: Vec::new(),
            made_by: HashMap::default(),
            broken: false,
            inside: 0,
        });
        let id = self.lower(p);
        let recorder = self.recorder.take().expect("recording");
        let recording = match recorder.made_by.get(&id) {
            Some(&result) if !recorder.broken => Some(Recording {
                steps: recorder.steps,
                result,
            }),
            _ => None,
        };
        self.memo.recordings.insert(p.clone(), recording);
        id
    }

    /// Takes the steps of `recording` in this program: the nodes lowering its polynomial
    /// here would make, in the order it would make them, so the program is the same.
    fn replay(&mut self, recording: &Recording) -> NodeId {
        let mut results: Vec<NodeId> = Vec::with_capacity(recording.steps.len());
        for step in &recording.steps {
            let id = match step {
                Step::Num(c) => self.num(c.clone()),
                Step::Atom(a) => self.atom(*a),
                Step::Work(w) => {
                    self.work += w;
                    NodeId(u32::MAX)
                }
                Step::Intern(node) => {
                    let mut node = node.clone();
                    for child in children_mut(&mut node) {
                        *child = results[child.0 as usize];
                    }
                    // children in this program's order, as `mul` and `sum` sort them
                    match &mut node {
                        Node::Mul(factors) => factors.sort(),
                        Node::Sum(terms) => terms.sort_by_key(|&(minus, id)| (minus, id)),
                        _ => {}
                    }
                    self.intern(node)
                }
            };
            results.push(id);
        }
        results[recording.result]
    }

    fn num(&mut self, c: Coef) -> NodeId {
        if let Some(r) = self.recorder.as_mut() {
            r.inside += 1;
        }
        let id = self.num_unrecorded(c.clone());
        if let Some(r) = self.recorder.as_mut() {
            r.inside -= 1;
            r.step(Step::Num(c), id);
        }
        id
    }

    fn num_unrecorded(&mut self, c: Coef) -> NodeId {
        match Constant::new(&c) {
            Some(k) => self.intern(Node::Num(k)),
            None => {
                let quantity = self.quantity;
                self.out_of_range
                    .get_or_insert_with(|| (quantity, scientific(&c)));
                // the program is refused in `finish`; any node keeps the lowering going
                self.intern(Node::Input(Input::Pi))
            }
        }
    }

    fn neg(&mut self, x: NodeId) -> NodeId {
        match self.program.node(x).clone() {
            Node::Neg(inner) => inner,
            _ => self.intern(Node::Neg(x)),
        }
    }

    fn mul(&mut self, factors: Vec<NodeId>) -> NodeId {
        let mut flat = Vec::new();
        let mut negative = false;
        for f in factors {
            match self.program.node(f).clone() {
                Node::Mul(inner) => flat.extend(inner),
                Node::Neg(inner) => {
                    negative = !negative;
                    match self.program.node(inner).clone() {
                        Node::Mul(i2) => flat.extend(i2),
                        _ => flat.push(inner),
                    }
                }
                Node::Num(c) if c.is_one() => {}
                _ => flat.push(f),
            }
        }
        flat.sort();
        let product = match flat.len() {
            0 => self.num(Coef::one()),
            1 => flat[0],
            _ => self.intern(Node::Mul(flat)),
        };
        if negative { self.neg(product) } else { product }
    }

    fn sum(&mut self, terms: Vec<(bool, NodeId)>) -> NodeId {
        let mut flat = Vec::new();
        for (minus, t) in terms {
            match self.program.node(t).clone() {
                Node::Sum(inner) => flat.extend(inner.into_iter().map(|(m, id)| (m != minus, id))),
                Node::Neg(inner) => match self.program.node(inner).clone() {
                    Node::Sum(terms) => {
                        flat.extend(terms.into_iter().map(|(m, id)| (m == minus, id)))
                    }
                    _ => flat.push((!minus, inner)),
                },
                _ => flat.push((minus, t)),
            }
        }
        // Positive terms first, so `a - b` rather than `-b + a`; stable otherwise.
        flat.sort_by_key(|&(minus, id)| (minus, id));
        match flat.as_slice() {
            [] => self.num(Coef::zero()),
            [(false, id)] => *id,
            [(true, id)] => {
                let id = *id;
                self.neg(id)
            }
            _ if flat.iter().all(|&(m, _)| m) => {
                let positive = flat.into_iter().map(|(_, id)| (false, id)).collect();
                let s = self.intern(Node::Sum(positive));
                self.neg(s)
            }
            _ => self.intern(Node::Sum(flat)),
        }
    }

    fn scale(&mut self, c: &Coef, x: NodeId) -> NodeId {
        let magnitude = c.abs();
        let product = if magnitude.is_one() {
            x
        } else {
            let k = self.num(magnitude);
            self.mul(vec![k, x])
        };
        if c.is_negative() {
            self.neg(product)
        } else {
            product
        }
    }

    /// `p` in the trigonometric basis with the fewest terms, angle by angle: the normal form
    /// keeps only cos powers, but `sin² u · x` is one term where `x − cos² u · x` is two.
    fn fewest_terms<'p>(&self, p: &'p Poly) -> std::borrow::Cow<'p, Poly> {
        // most polynomials have no cos² to trade: they are used as they are, not copied
        let mut best = std::borrow::Cow::Borrowed(p);
        for &(sin, cos) in &self.trig_pairs {
            if !best.terms().iter().any(|(m, _)| m.exponent(cos) >= 2) {
                continue;
            }
            let other = Algebra::cos_squares_to_sin(&best, sin, cos);
            if other.len() < best.len() {
                best = std::borrow::Cow::Owned(other);
            }
        }
        best
    }

    fn lower(&mut self, p: &Poly) -> NodeId {
        // Horner factoring recurses once per factored atom: deep for dense polynomials
        stacker::maybe_grow(64 * 1024, 1024 * 1024, || self.lower_unbounded(p))
    }

    fn lower_unbounded(&mut self, p: &Poly) -> NodeId {
        self.work += p.len() as u64;
        if let Some(r) = self.recorder.as_mut()
            && r.inside == 0
        {
            r.steps.push(Step::Work(p.len() as u64));
        }
        if let Some(c) = p.as_constant() {
            let k = self.num(c.abs());
            return if c.is_negative() { self.neg(k) } else { k };
        }
        let fewest = self.fewest_terms(p);
        let p: &Poly = &fewest;
        let (content, primitive) = p.primitive_part();
        // pulling out the content can push a coefficient out of f64's range even where
        // every coefficient of `p` is inside it: then it stays in
        let in_range = |c: &Coef| Constant::new(&c.abs()).is_some();
        let (content, primitive) =
            if in_range(&content) && primitive.terms().iter().all(|(_, c)| in_range(c)) {
                (content, primitive)
            } else {
                (Coef::one(), p.clone())
            };
        let common = primitive
            .terms()
            .iter()
            .skip(1)
            .fold(primitive.terms()[0].0.clone(), |g, (m, _)| g.gcd(m));
        let rest = Poly::from_terms(
            primitive
                .terms()
                .iter()
                .map(|(m, c)| (m.div(&common), c.clone())),
        );
        let core = match rest.single_term() {
            Some((m, c)) => {
                let node = self.monomial(m);
                self.scale(c, node)
            }
            None => self.factor_sum(&rest),
        };
        let g = self.monomial(&common);
        let product = self.mul(vec![g, core]);
        self.scale(&content, product)
    }

    /// A sum with no common factor: factor out the atom in most terms, recursively.
    fn factor_sum(&mut self, p: &Poly) -> NodeId {
        let mut counts: HashMap<AtomId, usize> = HashMap::default();
        for (m, _) in p.terms() {
            for &(a, e) in m.factors() {
                if e > 0 {
                    *counts.entry(a).or_default() += 1;
                }
            }
        }
        let best = counts
            .into_iter()
            .filter(|&(_, n)| n >= 2)
            .max_by_key(|&(a, n)| (n, std::cmp::Reverse(a)));
        let Some((atom, _)) = best else {
            let terms: Vec<(bool, NodeId)> = p
                .terms()
                .iter()
                .map(|(m, c)| {
                    let node = self.monomial(m);
                    let node = self.scale(&c.abs(), node);
                    (c.is_negative(), node)
                })
                .collect();
            return self.sum(terms);
        };
        let a = Monomial::from_pairs(vec![(atom, 1)]);
        let (with, without): (Vec<_>, Vec<_>) = p
            .terms()
            .iter()
            .cloned()
            .partition(|(m, _)| m.exponent(atom) > 0);
        let with = Poly::from_terms(with.into_iter().map(|(m, c)| (m.div(&a), c)));
        let inner = self.lower(&with);
        let atom_node = self.atom(atom);
        let factored = self.mul(vec![atom_node, inner]);
        if without.is_empty() {
            return factored;
        }
        let rest = self.lower(&Poly::from_terms(without));
        self.sum(vec![(false, factored), (false, rest)])
    }

    fn monomial(&mut self, m: &Monomial) -> NodeId {
        let mut factors = Vec::new();
        for &(a, e) in m.factors() {
            let base = self.atom(a);
            let base = if e < 0 {
                self.intern(Node::Recip(base))
            } else {
                base
            };
            let k = e.unsigned_abs();
            factors.push(if k == 1 {
                base
            } else {
                self.intern(Node::Pow(base, k))
            });
        }
        self.mul(factors)
    }

    fn atom(&mut self, a: AtomId) -> NodeId {
        if let Some(r) = self.recorder.as_mut() {
            r.inside += 1;
        }
        let id = self.atom_unrecorded(a);
        if let Some(r) = self.recorder.as_mut() {
            r.inside -= 1;
            r.step(Step::Atom(a), id);
        }
        id
    }

    fn atom_unrecorded(&mut self, a: AtomId) -> NodeId {
        if let Some(&id) = self.atoms.get(&a) {
            return id;
        }
        let id = match self.alg.atom(a).clone() {
            Atom::Sym(s) => match self.alg.sym(s).kind.clone() {
                SymKind::Parameter(k) if k >= self.base_parameters => {
                    let value = &self.derived_parameters[k - self.base_parameters];
                    let x = self.lower(value);
                    self.intern(Node::Derived(k, x))
                }
                kind => {
                    let input = match kind {
                        SymKind::Coordinate(i) => Input::Coordinate(i),
                        SymKind::Velocity(i) => Input::Velocity(i),
                        SymKind::Acceleration(i) => Input::Acceleration(i),
                        SymKind::Parameter(i) => Input::Parameter(i),
                        SymKind::Input(k) => Input::Control(k),
                        SymKind::Pi => Input::Pi,
                        SymKind::Local => {
                            unreachable!("integration variables are integrated out in expand")
                        }
                    };
                    self.intern(Node::Input(input))
                }
            },
            Atom::Sin(u) => {
                let x = self.lower(&u);
                self.intern(Node::Sin(x))
            }
            Atom::Cos(u) => {
                let x = self.lower(&u);
                self.intern(Node::Cos(x))
            }
            Atom::Root(u, 1) => self.lower(&u),
            Atom::Root(u, 2) => {
                let x = self.lower(&u);
                self.intern(Node::Sqrt(x))
            }
            Atom::Root(u, n) => {
                let x = self.lower(&u);
                self.intern(Node::Root(x, n))
            }
            Atom::Apply(f, u) => {
                let x = self.lower(&u);
                self.intern(Node::Apply(f, x))
            }
        };
        self.atoms.insert(a, id);
        id
    }
}

/// Multi-term common-subexpression elimination. Hash-consing shares only identical nodes;
/// here, repeatedly, the pair of factors that occurs in most products (or the pair of terms,
/// with their relative sign, in most sums) becomes a node of its own, and every product
/// (sum) that contains the pair uses it. Each step saves one operation per extra use.
fn share_pairs(program: Program, budget: &mut Budget) -> Result<Program, AlgebraError> {
    let mut nodes: Vec<Node> = program.nodes.iter().cloned().collect();
    let live = program.live_nodes();
    let mut users: Vec<usize> = live.iter().map(|id| id.0 as usize).collect();
    loop {
        // one unit per node looked at and per pair counted
        let mut scanned = users.len() as u64;
        // products
        let mut pairs: HashMap<(NodeId, NodeId), usize> = HashMap::default();
        let mut sums: HashMap<(NodeId, NodeId, bool), usize> = HashMap::default();
        for &u in &users {
            match &nodes[u] {
                Node::Mul(f) if f.len() >= 3 => {
                    scanned += (f.len() * f.len() / 2) as u64;
                    for (x, &a) in f.iter().enumerate() {
                        for &b in &f[x + 1..] {
                            if a != b {
                                *pairs.entry((a.min(b), a.max(b))).or_default() += 1;
                            }
                        }
                    }
                }
                Node::Sum(t) if t.len() >= 3 => {
                    scanned += (t.len() * t.len() / 2) as u64;
                    for (x, &(sa, a)) in t.iter().enumerate() {
                        for &(sb, b) in &t[x + 1..] {
                            if a != b {
                                let (lo, hi) = if a < b { (a, b) } else { (b, a) };
                                *sums.entry((lo, hi, sa == sb)).or_default() += 1;
                            }
                        }
                    }
                }
                _ => {}
            }
        }
        budget.charge(scanned)?;
        // the most frequent pair; ties go to the smallest ids, so the result is deterministic
        let best_mul = pairs
            .into_iter()
            .filter(|&(_, c)| c >= 2)
            .max_by_key(|&(k, c)| (c, std::cmp::Reverse(k)));
        let best_sum = sums
            .into_iter()
            .filter(|&(_, c)| c >= 2)
            .max_by_key(|&(k, c)| (c, std::cmp::Reverse(k)));
        match (best_mul, best_sum) {
            (Some(((a, b), cm)), s) if s.is_none_or(|(_, cs)| cm >= cs) => {
                let pair = NodeId(nodes.len() as u32);
                nodes.push(Node::Mul(vec![a, b]));
                for &u in &users {
                    if let Node::Mul(f) = &mut nodes[u]
                        && f.len() >= 3
                        && f.contains(&a)
                        && f.contains(&b)
                    {
                        // one occurrence each: a product may hold a factor twice
                        remove_one(f, |&x| x == a);
                        remove_one(f, |&x| x == b);
                        f.push(pair);
                        f.sort();
                    }
                }
                users.push(pair.0 as usize);
            }
            (_, Some(((a, b, same), _))) => {
                let pair = NodeId(nodes.len() as u32);
                nodes.push(Node::Sum(vec![(false, a), (!same, b)]));
                for &u in &users {
                    if let Node::Sum(t) = &mut nodes[u]
                        && t.len() >= 3
                    {
                        let sa = t.iter().find(|&&(_, x)| x == a).map(|&(s, _)| s);
                        let sb = t.iter().find(|&&(_, x)| x == b).map(|&(s, _)| s);
                        if let (Some(sa), Some(sb)) = (sa, sb)
                            && (sa == sb) == same
                        {
                            remove_one(t, |&(_, x)| x == a);
                            remove_one(t, |&(_, x)| x == b);
                            // a ± b enters with a's sign
                            t.push((sa, pair));
                            t.sort_by_key(|&(m, id)| (m, id));
                        }
                    }
                }
                users.push(pair.0 as usize);
            }
            _ => break,
        }
    }
    Ok(rebuild(&nodes, &program.outputs))
}

/// `node` with each child `x` replaced by `f(x)`, the factors of a product and the terms of
/// a sum sorted again, so equal nodes intern to one.
fn with_children(node: Node, mut f: impl FnMut(NodeId) -> NodeId) -> Node {
    match node {
        Node::Num(_) | Node::Input(_) => node,
        Node::Derived(k, a) => Node::Derived(k, f(a)),
        Node::Sin(a) => Node::Sin(f(a)),
        Node::Cos(a) => Node::Cos(f(a)),
        Node::Sqrt(a) => Node::Sqrt(f(a)),
        Node::Root(a, n) => Node::Root(f(a), n),
        Node::Apply(e, a) => Node::Apply(e, f(a)),
        Node::Recip(a) => Node::Recip(f(a)),
        Node::Pow(a, k) => Node::Pow(f(a), k),
        Node::Neg(a) => Node::Neg(f(a)),
        Node::Mul(factors) => {
            let mut factors: Vec<NodeId> = factors.into_iter().map(f).collect();
            factors.sort();
            Node::Mul(factors)
        }
        Node::Sum(terms) => {
            let mut terms: Vec<(bool, NodeId)> =
                terms.into_iter().map(|(m, x)| (m, f(x))).collect();
            terms.sort_by_key(|&(m, id)| (m, id));
            Node::Sum(terms)
        }
    }
}

/// Removes the first element matching `pred`.
fn remove_one<T>(v: &mut Vec<T>, pred: impl Fn(&T) -> bool) {
    if let Some(i) = v.iter().position(pred) {
        v.remove(i);
    }
}

/// A program from `nodes` (children possibly after parents) and outputs into them:
/// reachable nodes re-interned children first, so ids are in dependency order again.
fn rebuild(nodes: &[Node], outputs: &[Output]) -> Program {
    let mut program = Program {
        nodes: IndexSet::with_capacity_and_hasher(nodes.len(), Default::default()),
        outputs: Vec::with_capacity(outputs.len()),
    };
    // ids are dense, so the old-to-new map is a vector, not a hash map
    let mut map: Vec<Option<NodeId>> = vec![None; nodes.len()];
    fn visit(
        id: NodeId,
        nodes: &[Node],
        map: &mut Vec<Option<NodeId>>,
        program: &mut Program,
    ) -> NodeId {
        if let Some(m) = map[id.0 as usize] {
            return m;
        }
        stacker::maybe_grow(64 * 1024, 1024 * 1024, || {
            visit_unbounded(id, nodes, map, program)
        })
    }
    fn visit_unbounded(
        id: NodeId,
        nodes: &[Node],
        map: &mut Vec<Option<NodeId>>,
        program: &mut Program,
    ) -> NodeId {
        let node = with_children(nodes[id.0 as usize].clone(), |x| {
            visit(x, nodes, map, program)
        });
        let (i, _) = program.nodes.insert_full(node);
        let new = NodeId(i as u32);
        map[id.0 as usize] = Some(new);
        new
    }
    for o in outputs {
        let value = o.value.map(|v| visit(v, nodes, &mut map, &mut program));
        program.outputs.push(Output { value, ..o.clone() });
    }
    program
}
