//! One straight-line program as statements and expressions of a target language.
//!
//! In: a [`Program`] and the model's [`Names`]. Out: statements that name the arguments
//! read, each sin/cos pair once, every derived parameter and every subexpression used twice
//! or more, and expressions that inline the rest. What differs between Rust and C is only
//! how each form is written, a [`Syntax`]; which nodes get names, in what order and under
//! which name is decided here once, so both printers compute the same values in the same
//! order.

use super::{Names, stable_name};
use crate::simplify::{Input, Node, NodeId, Program};
use crate::symbolic::Elementary;
// Fx is several times faster than the default SipHash on the small keys the derivation
// hashes, and nothing here depends on iteration order
use rustc_hash::FxHashMap as HashMap;
use std::collections::BTreeSet;

/// A function of one operand in a program.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Call {
    Sin,
    Cos,
    Sqrt,
    /// The n-th root, n ≥ 3.
    Root(u32),
    Apply(Elementary),
}

/// How a target language writes the forms of a program. `compound` says an operand is
/// neither a name, a number nor a call, so that a language whose calls are methods
/// (`x.sin()`) can put it in parentheses.
pub(crate) trait Syntax {
    /// A piece of code: tokens for Rust, text for C.
    type Code: Clone;

    /// The text a temporary's name is drawn from.
    fn text(&self, code: &Self::Code) -> String;
    /// A name bound earlier or given by the model.
    fn name(&self, name: &str) -> Self::Code;
    /// A finite constant.
    fn number(&self, value: f64) -> Self::Code;
    /// How an argument, a parameter or π is read where it is bound.
    fn read(&self, input: Input, names: &Names) -> Self::Code;
    /// The statement binding `name` to `value`.
    fn bind(&self, name: &str, value: Self::Code) -> Self::Code;
    /// The statement(s) binding the sine and cosine of the bound `arg`.
    fn sin_cos(&self, arg: &str, sin: &str, cos: &str) -> Self::Code;
    /// `f(x)`.
    fn call(&self, f: Call, x: Self::Code, compound: bool) -> Self::Code;
    /// `1 / x`.
    fn reciprocal(&self, x: Self::Code, compound: bool) -> Self::Code;
    /// `x^k` for a k the program does not write out as a product.
    fn power(&self, x: Self::Code, k: u32, compound: bool) -> Self::Code;
    /// `a * b * ...`, factors already parenthesised where needed.
    fn product(&self, factors: Vec<Self::Code>) -> Self::Code;
    /// `a + b - c ...`: each term with whether it is subtracted.
    fn sum(&self, terms: Vec<(bool, Self::Code)>) -> Self::Code;
    /// `-x`, x already parenthesised where needed.
    fn negation(&self, x: Self::Code) -> Self::Code;
    /// `(x)`.
    fn parenthesised(&self, x: Self::Code) -> Self::Code;
}

/// Prints one program in one [`Syntax`]: the statements bound so far, and expressions for
/// any node in terms of them.
pub(crate) struct Printer<'a, S: Syntax> {
    pub(crate) syntax: S,
    pub(crate) names: &'a Names,
    pub(crate) program: &'a Program,
    pub(crate) bound: HashMap<NodeId, String>,
    pub(crate) statements: Vec<S::Code>,
    /// The temporaries' names taken in this function.
    temporaries: BTreeSet<String>,
}

impl<'a, S: Syntax> Printer<'a, S> {
    pub(crate) fn new(syntax: S, names: &'a Names, program: &'a Program) -> Self {
        Printer {
            syntax,
            names,
            program,
            bound: HashMap::default(),
            statements: Vec::new(),
            temporaries: BTreeSet::new(),
        }
    }

    fn bind(&mut self, id: NodeId, name: String, value: S::Code) {
        self.statements.push(self.syntax.bind(&name, value));
        self.bound.insert(id, name);
    }

    /// The name of a temporary holding `value`: `t` and a number drawn from the value's text,
    /// which names only earlier temporaries and the model's own names, so an edit of the model
    /// file renames only the temporaries whose values it changes.
    fn temporary(&mut self, value: &S::Code) -> String {
        let name = stable_name('t', &self.syntax.text(value), &self.temporaries);
        self.temporaries.insert(name.clone());
        name
    }

    /// Binds the arguments that are read, each sin/cos pair once, every derived parameter
    /// and every subexpression used twice or more.
    pub(crate) fn bind_all(&mut self) {
        self.bind_where(|_| true);
    }

    /// [`Self::bind_all`] for the live nodes `include` keeps.
    pub(crate) fn bind_where(&mut self, include: impl Fn(NodeId) -> bool) {
        let program = self.program;
        let live: Vec<NodeId> = program
            .live_nodes()
            .into_iter()
            .filter(|&id| include(id))
            .collect();
        let uses = program.use_counts();
        let mut inputs: Vec<(Input, NodeId)> = live
            .iter()
            .filter_map(|&id| match program.node(id) {
                Node::Input(i) => Some((*i, id)),
                _ => None,
            })
            .collect();
        inputs.sort();
        for (input, id) in inputs {
            if let Some(local) = self.names.local(input) {
                let value = self.syntax.read(input, self.names);
                self.bind(id, local, value);
            }
        }
        // the arguments of sin/cos are bound, so each angle's sin and cos are computed once
        let mut trig_args: Vec<NodeId> = live
            .iter()
            .filter_map(|&id| match program.node(id) {
                Node::Sin(x) | Node::Cos(x) => Some(*x),
                _ => None,
            })
            .collect();
        trig_args.sort();
        trig_args.dedup();
        for &id in &live {
            if self.bound.contains_key(&id) {
                continue;
            }
            match program.node(id) {
                Node::Sin(x) | Node::Cos(x) => self.bind_sin_cos(*x, &live),
                Node::Derived(k, x) => {
                    let value = self.expr(*x);
                    self.bind(id, self.names.parameters[*k].clone(), value);
                }
                Node::Num(_) | Node::Input(_) => {}
                _ if uses[id.0 as usize] >= 2 && !trig_args.contains(&id) => {
                    let value = self.expr(id);
                    let name = self.temporary(&value);
                    self.bind(id, name, value);
                }
                _ => {}
            }
        }
    }

    /// The sine and cosine of `x` bound together, or only the one of them the program uses.
    fn bind_sin_cos(&mut self, x: NodeId, live: &[NodeId]) {
        let arg = match self.bound.get(&x) {
            Some(name) => name.clone(),
            None => {
                let value = self.expr(x);
                let name = self.temporary(&value);
                self.bind(x, name.clone(), value);
                name
            }
        };
        let find = |node: Node| {
            live.iter()
                .copied()
                .find(|&id| *self.program.node(id) == node)
        };
        let (sin, cos) = (find(Node::Sin(x)), find(Node::Cos(x)));
        let (sin_name, cos_name) = (format!("sin_{arg}"), format!("cos_{arg}"));
        let operand = self.syntax.name(&arg);
        match (sin, cos) {
            (Some(s), Some(c)) => {
                self.statements
                    .push(self.syntax.sin_cos(&arg, &sin_name, &cos_name));
                self.bound.insert(s, sin_name);
                self.bound.insert(c, cos_name);
            }
            (Some(s), None) => {
                let value = self.syntax.call(Call::Sin, operand, false);
                self.bind(s, sin_name, value);
            }
            (None, Some(c)) => {
                let value = self.syntax.call(Call::Cos, operand, false);
                self.bind(c, cos_name, value);
            }
            (None, None) => {}
        }
    }

    /// The expression for `id`, inlining what is not bound.
    pub(crate) fn expr(&self, id: NodeId) -> S::Code {
        stacker::maybe_grow(64 * 1024, 1024 * 1024, || self.expr_unbounded(id))
    }

    fn expr_unbounded(&self, id: NodeId) -> S::Code {
        let s = &self.syntax;
        if let Some(name) = self.bound.get(&id) {
            return s.name(name);
        }
        let call = |f: Call, x: NodeId| s.call(f, self.expr(x), self.is_compound(x));
        match self.program.node(id) {
            Node::Num(c) => s.number(c.value()),
            Node::Input(i) => match self.names.local(*i) {
                Some(name) => s.name(&name),
                // a shorthand input is read in place
                None => s.read(*i, self.names),
            },
            Node::Derived(k, _) => s.name(&self.names.parameters[*k]),
            Node::Sin(x) => call(Call::Sin, *x),
            Node::Cos(x) => call(Call::Cos, *x),
            Node::Sqrt(x) => call(Call::Sqrt, *x),
            Node::Root(x, n) => call(Call::Root(*n), *x),
            Node::Apply(f, x) => call(Call::Apply(*f), *x),
            Node::Recip(x) => s.reciprocal(self.expr(*x), self.is_compound(*x)),
            Node::Pow(x, k) => {
                if self.is_name(*x) && *k <= 3 {
                    // x * x is cheaper than a call for the small powers models have
                    s.product((0..*k).map(|_| self.expr(*x)).collect())
                } else {
                    s.power(self.expr(*x), *k, self.is_compound(*x))
                }
            }
            Node::Mul(factors) => s.product(factors.iter().map(|&f| self.factor(f)).collect()),
            Node::Sum(terms) => s.sum(
                terms
                    .iter()
                    .map(|&(minus, t)| {
                        // a subtracted sum keeps its parentheses; the lowering flattens most away
                        let e = self.expr(t);
                        let sum = !self.is_name(t) && matches!(self.program.node(t), Node::Sum(_));
                        (minus, if minus && sum { s.parenthesised(e) } else { e })
                    })
                    .collect(),
            ),
            Node::Neg(x) => s.negation(self.factor(*x)),
        }
    }

    fn is_name(&self, id: NodeId) -> bool {
        self.bound.contains_key(&id)
            || matches!(self.program.node(id), Node::Input(_) | Node::Derived(..))
    }

    /// Whether `id` is printed as more than a name, a number or a call.
    fn is_compound(&self, id: NodeId) -> bool {
        !self.is_name(id)
            && !matches!(
                self.program.node(id),
                Node::Num(_)
                    | Node::Sin(_)
                    | Node::Cos(_)
                    | Node::Sqrt(_)
                    | Node::Root(..)
                    | Node::Apply(..)
            )
    }

    /// `id` as a factor of a product: sums, negations and reciprocals in parentheses.
    fn factor(&self, id: NodeId) -> S::Code {
        let e = self.expr(id);
        if self.is_name(id) {
            return e;
        }
        match self.program.node(id) {
            Node::Sum(_) | Node::Neg(_) | Node::Recip(_) => self.syntax.parenthesised(e),
            _ => e,
        }
    }
}
