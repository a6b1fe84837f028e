//! A model bound to its parameters, evaluated over many states: in, a [`Quantity`] and k
//! states' arguments laid out state after state; out, each result's values for every state
//! written into its own slice (the NumPy array it becomes), or the first state that failed
//! with its reason.
//!
//! The work is split over the cores by rayon; each state is one call of a
//! [`StateEvaluator`]: the generated, monomorphised functions ([`crate::quantity::evaluate`]),
//! or a model file's tapes ([`crate::tapes`]).

use crate::quantity::{Argument, Quantity, evaluate};
use crane_models::{LagrangianModel, ModelVisitor};
use rayon::prelude::*;

/// A failure at one state of a batch.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Failure {
    /// The state's index in the batch.
    pub state: usize,
    /// What went wrong, in the CLI's words.
    pub why: String,
}

/// The states of one call: each argument's values, `states` × its length, or one state's
/// values repeated for all.
pub struct Batch<'a> {
    /// The number of states k.
    pub states: usize,
    /// Per argument of the quantity: its values and whether they are the same for every state.
    pub arguments: Vec<(&'a [f64], bool)>,
}

/// A model with its parameters bound, for any quantity and batch.
pub trait Engine: Send + Sync {
    /// Evaluates `quantity` over `batch` into `outputs`, one slice per result of
    /// [`Quantity::results`], each holding the states' values one state after another.
    fn run(
        &self,
        quantity: Quantity,
        batch: &Batch,
        outputs: &mut [&mut [f64]],
    ) -> Result<(), Failure>;
}

/// A model with its parameters bound, at one state: what a batch runs once per state.
pub trait StateEvaluator: Send + Sync {
    /// Scratch space each thread keeps across the states it evaluates.
    type Scratch: Default;
    /// The numbers of coordinates and inputs.
    fn dimensions(&self) -> (usize, usize);
    /// `quantity` at one state: `arguments` one slice per [`Quantity::arguments`], `slots`
    /// one per result of [`Quantity::results`]; an error in the CLI's words.
    fn evaluate(
        &self,
        quantity: Quantity,
        arguments: &[&[f64]],
        slots: &mut [&mut [f64]],
        scratch: &mut Self::Scratch,
    ) -> Result<(), String>;
}

/// States per task: enough to make rayon's overhead (about a microsecond a task) vanish
/// beside the work, few enough to balance the cores.
const STATES_PER_TASK: usize = 64;

/// States `first..` of the batch into `slices`, one per result, each covering those states.
fn task<E: StateEvaluator>(
    engine: &E,
    quantity: Quantity,
    batch: &Batch,
    first: usize,
    slices: &mut [&mut [f64]],
) -> Result<(), Failure> {
    let (n, m) = engine.dimensions();
    let sizes: Vec<usize> = quantity
        .results()
        .iter()
        .map(|(_, s)| s.size(n, m))
        .collect();
    let lengths: Vec<usize> = quantity
        .arguments()
        .iter()
        .map(|a: &Argument| a.length(n, m))
        .collect();
    let count = (batch.states - first).min(STATES_PER_TASK);
    let mut scratch = E::Scratch::default();
    // at most three arguments (q, q̇ and a third): no allocation for them per state
    let mut arguments: [&[f64]; 3] = [&[]; 3];
    for offset in 0..count {
        let state = first + offset;
        for (i, (&(values, shared), &length)) in batch.arguments.iter().zip(&lengths).enumerate() {
            let start = if shared { 0 } else { state * length };
            arguments[i] = &values[start..start + length];
        }
        let mut slots: Vec<&mut [f64]> = slices
            .iter_mut()
            .zip(&sizes)
            .map(|(slice, &size)| &mut slice[offset * size..(offset + 1) * size])
            .collect();
        engine
            .evaluate(quantity, &arguments, &mut slots, &mut scratch)
            .map_err(|why| Failure { state, why })?;
    }
    Ok(())
}

impl<E: StateEvaluator> Engine for E {
    fn run(
        &self,
        quantity: Quantity,
        batch: &Batch,
        outputs: &mut [&mut [f64]],
    ) -> Result<(), Failure> {
        let (n, m) = self.dimensions();
        let tasks = batch.states.div_ceil(STATES_PER_TASK);
        // each output cut into the tasks' parts, then regrouped by task
        let mut parts: Vec<Vec<&mut [f64]>> = (0..tasks).map(|_| Vec::new()).collect();
        for (output, (_, shape)) in outputs.iter_mut().zip(quantity.results()) {
            let size = shape.size(n, m);
            if size == 0 {
                parts.iter_mut().for_each(|p| p.push(&mut []));
                continue;
            }
            for (part, chunk) in parts
                .iter_mut()
                .zip(output.chunks_mut(STATES_PER_TASK * size))
            {
                part.push(chunk);
            }
        }
        if tasks == 1 {
            // one task: waking the pool would cost more than the work
            let mut slices = parts.pop().expect("one task");
            return task(self, quantity, batch, 0, &mut slices);
        }
        let failures: Vec<Failure> = parts
            .into_par_iter()
            .enumerate()
            .filter_map(|(t, mut slices)| {
                task(self, quantity, batch, t * STATES_PER_TASK, &mut slices).err()
            })
            .collect();
        // the first state that failed, as a loop over the states would report it
        match failures.into_iter().min_by_key(|f| f.state) {
            Some(failure) => Err(failure),
            None => Ok(()),
        }
    }
}

struct BoundModel<M: LagrangianModel<N>, const N: usize> {
    params: M::Params<f64>,
}

impl<M: LagrangianModel<N>, const N: usize> StateEvaluator for BoundModel<M, N> {
    type Scratch = ();

    fn dimensions(&self) -> (usize, usize) {
        (N, M::INPUTS.len())
    }

    fn evaluate(
        &self,
        quantity: Quantity,
        arguments: &[&[f64]],
        slots: &mut [&mut [f64]],
        _: &mut (),
    ) -> Result<(), String> {
        evaluate::<M, N>(&self.params, quantity, arguments, slots)
    }
}

struct Bind<'a>(&'a [f64]);

impl ModelVisitor for Bind<'_> {
    type Output = Option<Box<dyn Engine>>;
    fn visit<M: LagrangianModel<N> + 'static, const N: usize>(self) -> Self::Output {
        Some(Box::new(BoundModel::<M, N> {
            params: M::params_from_slice(self.0)?,
        }))
    }
}

/// The model `id` with `params` (one per parameter, in order); None for an unknown id or a
/// wrong number of parameters.
pub fn bind(id: &str, params: &[f64]) -> Option<Box<dyn Engine>> {
    crane_models::generated::visit(id, Bind(params)).flatten()
}
