//! Evaluate stage: the programs of one model file run at run time, without a compiler.
//!
//! In: a model file's text, through parse → expand → derive → simplify, the same pipeline
//! `generate` runs. Out: a [`TapeModel`], every generated function's program as a [`Tape`] of
//! register instructions in the program's own order, to be run on `f64` slices. This is the
//! emit stage's alternative for a model that is edited and evaluated at once (from Python):
//! the same programs, so the same values as the generated Rust to rounding, at the cost of an
//! interpreter's dispatch per operation.

use crate::diagnostic::Diagnostic;
use crate::functions::{FUNCTIONS, Function, Shape};
use crate::generate::derive_programs;
use crate::parse::ModelFile;
use crate::simplify::{Input, Node, NodeId, Program};
use crate::symbolic::Elementary;
use rustc_hash::FxHashMap as HashMap;

/// One instruction: the value of one register from earlier registers or the arguments.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Op {
    Constant(f64),
    Coordinate(u32),
    Velocity(u32),
    Acceleration(u32),
    Parameter(u32),
    Control(u32),
    Hoisted(u32),
    Copy(u32),
    Sin(u32),
    Cos(u32),
    Sqrt(u32),
    Power(u32, f64),
    Tanh(u32),
    Exp(u32),
    Abs(u32),
    Sign(u32),
    RootOfSquares(u32),
    ReciprocalRootOfSquares(u32),
    Reciprocal(u32),
    Integer(u32, i32),
    /// The product of `operands[start..start + len]`.
    Product(u32, u32),
    /// The signed sum of `operands[start..start + len]`.
    Sum(u32, u32),
    Negation(u32),
}

/// What a program reads, per call.
#[derive(Clone, Copy, Debug, Default)]
pub struct Arguments<'a> {
    /// q.
    pub q: &'a [f64],
    /// q̇.
    pub qd: &'a [f64],
    /// q̈.
    pub qdd: &'a [f64],
    /// u.
    pub u: &'a [f64],
    /// The base parameters, in file order.
    pub params: &'a [f64],
    /// The outputs of the parameters' program ([`TapeModel::hoisted`]).
    pub hoisted: &'a [f64],
}

/// Where one register's value goes: output `output`, flat index `index` (row-major), and its
/// mirror for the upper triangle of a symmetric matrix.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Store {
    output: u32,
    index: u32,
    mirror: Option<u32>,
    register: u32,
}

/// One program as register instructions: register k is the value of instruction k.
#[derive(Clone, Debug, PartialEq)]
pub struct Tape {
    ops: Vec<Op>,
    /// The operands of products and sums, with whether each term is subtracted.
    operands: Vec<(bool, u32)>,
    stores: Vec<Store>,
    /// Per output, its number of values.
    sizes: Vec<usize>,
}

/// Why a program cannot be made a tape (a node the evaluator does not know how to read).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TapeError(String);

impl std::fmt::Display for TapeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

fn index(i: usize) -> u32 {
    u32::try_from(i).expect("programs have far fewer than 2³² nodes")
}

impl Tape {
    /// The tape of `program`, whose outputs have the shapes `shapes` for n coordinates and m
    /// inputs.
    /// `n` coordinates, `m` inputs and `k` points of the view size the outputs.
    fn compile(
        program: &Program,
        shapes: &[Shape],
        (n, m, k): (usize, usize, usize),
    ) -> Result<Tape, TapeError> {
        let live = program.live_nodes();
        let mut register: HashMap<NodeId, u32> = HashMap::default();
        let mut ops = Vec::with_capacity(live.len());
        let mut operands = Vec::new();
        for id in live {
            let r = |x: &NodeId| register[x];
            let op = match program.node(id) {
                Node::Num(c) => Op::Constant(c.value()),
                Node::Input(Input::Coordinate(i)) => Op::Coordinate(index(*i)),
                Node::Input(Input::Velocity(i)) => Op::Velocity(index(*i)),
                Node::Input(Input::Acceleration(i)) => Op::Acceleration(index(*i)),
                Node::Input(Input::Parameter(i)) => Op::Parameter(index(*i)),
                Node::Input(Input::Control(i)) => Op::Control(index(*i)),
                Node::Input(Input::Hoisted(i)) => Op::Hoisted(index(*i)),
                Node::Input(Input::Pi) => Op::Constant(std::f64::consts::PI),
                // a derived parameter is its formula, which the program holds
                Node::Derived(_, x) => Op::Copy(r(x)),
                Node::Sin(x) => Op::Sin(r(x)),
                Node::Cos(x) => Op::Cos(r(x)),
                Node::Sqrt(x) => Op::Sqrt(r(x)),
                Node::Root(x, k) => Op::Power(r(x), 1.0 / f64::from(*k)),
                Node::Apply(f, x) => match f {
                    Elementary::Tanh => Op::Tanh(r(x)),
                    Elementary::Exp => Op::Exp(r(x)),
                    Elementary::Abs => Op::Abs(r(x)),
                    Elementary::Sign => Op::Sign(r(x)),
                    Elementary::RootOfSquares => Op::RootOfSquares(r(x)),
                    Elementary::ReciprocalRootOfSquares => Op::ReciprocalRootOfSquares(r(x)),
                },
                Node::Recip(x) => Op::Reciprocal(r(x)),
                Node::Pow(x, k) => Op::Integer(
                    r(x),
                    i32::try_from(*k)
                        .map_err(|_| TapeError(format!("the power {k} is too large")))?,
                ),
                Node::Mul(factors) => {
                    let start = index(operands.len());
                    operands.extend(factors.iter().map(|f| (false, r(f))));
                    Op::Product(start, index(factors.len()))
                }
                Node::Sum(terms) => {
                    let start = index(operands.len());
                    operands.extend(terms.iter().map(|(minus, t)| (*minus, r(t))));
                    Op::Sum(start, index(terms.len()))
                }
                Node::Neg(x) => Op::Negation(r(x)),
            };
            register.insert(id, index(ops.len()));
            ops.push(op);
        }
        // row-major, but the view's points one after the other (x, y, z each), as the
        // columns of the Rust's 3 × K matrix lie in memory
        let flat = |shape: Shape, row: usize, col: usize| match shape {
            Shape::Scalar | Shape::Vector => row,
            Shape::Square | Shape::Symmetric => row * n + col,
            Shape::InputColumns => row * m + col,
            Shape::Points => col * 3 + row,
        };
        let stores = program
            .outputs
            .iter()
            .filter_map(|o| {
                let value = o.value?;
                let shape = shapes[o.output];
                let mirror = (shape == Shape::Symmetric && o.row != o.col)
                    .then(|| index(flat(shape, o.col, o.row)));
                Some(Store {
                    output: index(o.output),
                    index: index(flat(shape, o.row, o.col)),
                    mirror,
                    register: register[&value],
                })
            })
            .collect();
        let sizes = shapes
            .iter()
            .map(|&s| match s {
                Shape::Scalar => 1,
                Shape::Vector => n,
                Shape::Square | Shape::Symmetric => n * n,
                Shape::InputColumns => n * m,
                Shape::Points => 3 * k,
            })
            .collect();
        Ok(Tape {
            ops,
            operands,
            stores,
            sizes,
        })
    }

    /// The number of registers a run needs.
    pub fn registers(&self) -> usize {
        self.ops.len()
    }

    /// The number of values of each output.
    pub fn sizes(&self) -> &[usize] {
        &self.sizes
    }

    /// Runs the tape on `arguments`, writing each output row-major into its slice of
    /// `outputs` (each of its size; the entries the program holds as zero are set to 0).
    /// `registers` is scratch space of at least [`Self::registers`] values.
    pub fn run(&self, arguments: &Arguments, registers: &mut [f64], outputs: &mut [&mut [f64]]) {
        let r = &mut registers[..self.ops.len()];
        for k in 0..self.ops.len() {
            let value = match self.ops[k] {
                Op::Constant(c) => c,
                Op::Coordinate(i) => arguments.q[i as usize],
                Op::Velocity(i) => arguments.qd[i as usize],
                Op::Acceleration(i) => arguments.qdd[i as usize],
                Op::Parameter(i) => arguments.params[i as usize],
                Op::Control(i) => arguments.u[i as usize],
                Op::Hoisted(i) => arguments.hoisted[i as usize],
                Op::Copy(x) => r[x as usize],
                Op::Sin(x) => r[x as usize].sin(),
                Op::Cos(x) => r[x as usize].cos(),
                Op::Sqrt(x) => r[x as usize].sqrt(),
                Op::Power(x, e) => r[x as usize].powf(e),
                Op::Tanh(x) => r[x as usize].tanh(),
                Op::Exp(x) => r[x as usize].exp(),
                Op::Abs(x) => r[x as usize].abs(),
                Op::Sign(x) => r[x as usize].signum(),
                Op::RootOfSquares(x) => r[x as usize].max(0.0).sqrt(),
                Op::ReciprocalRootOfSquares(x) => {
                    let v = r[x as usize];
                    if v > 0.0 { 1.0 / v.sqrt() } else { 0.0 }
                }
                Op::Reciprocal(x) => 1.0 / r[x as usize],
                Op::Integer(x, k) => r[x as usize].powi(k),
                Op::Product(start, len) => {
                    let terms = &self.operands[start as usize..(start + len) as usize];
                    terms.iter().fold(1.0, |p, &(_, t)| p * r[t as usize])
                }
                Op::Sum(start, len) => {
                    let terms = &self.operands[start as usize..(start + len) as usize];
                    let (first, rest) = terms.split_first().expect("a sum has terms");
                    let head = if first.0 {
                        -r[first.1 as usize]
                    } else {
                        r[first.1 as usize]
                    };
                    rest.iter().fold(head, |s, &(minus, t)| {
                        if minus {
                            s - r[t as usize]
                        } else {
                            s + r[t as usize]
                        }
                    })
                }
                Op::Negation(x) => -r[x as usize],
            };
            r[k] = value;
        }
        for out in outputs.iter_mut() {
            out.fill(0.0);
        }
        for s in &self.stores {
            let value = r[s.register as usize];
            let out = &mut outputs[s.output as usize];
            out[s.index as usize] = value;
            if let Some(m) = s.mirror {
                out[m as usize] = value;
            }
        }
    }
}

/// A model file's every generated function as a tape, with the file's metadata.
#[derive(Clone, Debug)]
pub struct TapeModel {
    /// The parsed model file: id, title, source, coordinates, parameters, inputs.
    pub model: ModelFile,
    functions: Vec<(&'static Function, Tape)>,
    parameters: Tape,
}

impl TapeModel {
    /// Runs the pipeline on the model file `path` (shown as given) with contents `text`:
    /// the diagnostics `generate` gives, at the file's line and column.
    pub fn new(path: &str, text: &str) -> Result<TapeModel, Diagnostic> {
        let (model, programs) = derive_programs(path, text)?;
        let n = model.coordinates.len();
        let m = model.input_names().len();
        let k = model.visual.points.len();
        let fail = |e: TapeError| model.error(model.kinetic.span, e.to_string());
        let functions = programs
            .iter()
            .map(|(function, program)| {
                let shapes: Vec<Shape> = function.outputs.iter().map(|q| q.shape()).collect();
                Tape::compile(program, &shapes, (n, m, k)).map(|tape| (function, tape))
            })
            .collect::<Result<Vec<_>, _>>()
            .map_err(fail)?;
        let hoisted = programs
            .parameters
            .outputs
            .iter()
            .map(|o| o.row + 1)
            .max()
            .unwrap_or(0);
        let parameters =
            Tape::compile(&programs.parameters, &[Shape::Vector], (hoisted, 0, 0)).map_err(fail)?;
        Ok(TapeModel {
            model,
            functions,
            parameters,
        })
    }

    /// Reads and runs the pipeline on the model file at `path`.
    pub fn from_file(path: &std::path::Path) -> Result<TapeModel, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        TapeModel::new(&path.display().to_string(), &text).map_err(|d| d.to_string())
    }

    /// The tape of the generated function `name` (a row of [`FUNCTIONS`]).
    pub fn function(&self, name: &str) -> Option<&Tape> {
        self.functions
            .iter()
            .find(|(f, _)| f.name == name)
            .map(|(_, t)| t)
    }

    /// The names of the functions, in the table's order.
    pub fn function_names(&self) -> impl Iterator<Item = &'static str> + '_ {
        FUNCTIONS.iter().map(|f| f.name)
    }

    /// What the parameters' program computes of `params` (the base parameters): the values
    /// [`Arguments::hoisted`] must hold, computed once per parameter set.
    pub fn hoisted(&self, params: &[f64]) -> Vec<f64> {
        let mut registers = vec![0.0; self.parameters.registers()];
        let mut values = vec![0.0; self.parameters.sizes()[0]];
        let arguments = Arguments {
            params,
            ..Arguments::default()
        };
        self.parameters
            .run(&arguments, &mut registers, &mut [&mut values]);
        values
    }
}
