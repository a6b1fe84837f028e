//! The `Model` class: in, a model id with parameter overrides by name, and NumPy arrays of
//! one state (shape (n,)) or a batch (shape (k, n)); out, NumPy arrays of the results, or a
//! `CraneError` with the CLI's message.

use crate::engine::{Batch, Engine, bind};
use crate::quantity::{Argument, Quantity, Shape};
use numpy::ndarray::IxDyn;
use numpy::{
    AllowTypeChange, PyArrayDyn, PyArrayLikeDyn, PyArrayMethods, PyReadonlyArrayDyn,
    PyUntypedArrayMethods,
};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use std::sync::Arc;

use crate::description::Description;
use crate::tapes::TapeEngine;
use build_tools::tape::TapeModel;

/// The largest model file read: far beyond any crane's (the largest shipped is a few KB).
const MAX_MODEL_BYTES: u64 = 1 << 20;

pyo3::create_exception!(
    crane_lagrange,
    CraneError,
    pyo3::exceptions::PyValueError,
    "A bad argument or a result that is not a number, with the message the `crane` CLI gives."
);

fn error(message: impl Into<String>) -> PyErr {
    CraneError::new_err(message.into())
}

/// Where a model's code comes from.
#[derive(Clone)]
enum Origin {
    /// Generated and compiled in, looked up by id.
    Compiled,
    /// A model file run through the pipeline at run time (the path as given), its functions
    /// evaluated from tapes.
    File(String, Arc<TapeModel>),
}

/// A model with its parameters bound.
#[pyclass(frozen, module = "crane_lagrange")]
pub struct Model {
    description: Arc<Description>,
    origin: Origin,
    values: Vec<f64>,
    engine: Box<dyn Engine>,
}

/// An argument's values: borrowed from a contiguous float64 array (no copy), or owned (a
/// list converted, a strided array, or zeros for an argument left out).
enum Values<'py> {
    Borrowed(PyReadonlyArrayDyn<'py, f64>),
    Owned(Vec<f64>),
}

impl Values<'_> {
    fn as_slice(&self) -> &[f64] {
        match self {
            Values::Borrowed(array) => array.as_slice().expect("checked contiguous"),
            Values::Owned(values) => values,
        }
    }
}

/// One argument as given: its values and, for a batch, the number of states.
struct Given<'py> {
    values: Values<'py>,
    states: Option<usize>,
}

fn read<'py>(
    argument: Argument,
    object: &Bound<'py, PyAny>,
    length: usize,
) -> PyResult<Given<'py>> {
    // an array of float64 already, the common case, is read in place
    if let Ok(array) = object.cast::<PyArrayDyn<f64>>() {
        let readonly = array
            .try_readonly()
            .map_err(|e| error(format!("`{}` cannot be read: {e}", argument.name())))?;
        let shape = readonly.shape().to_vec();
        let values = if readonly.as_slice().is_ok() {
            Values::Borrowed(readonly)
        } else {
            Values::Owned(readonly.as_array().iter().copied().collect())
        };
        return shaped(argument, shape, values, length);
    }
    let name = argument.name();
    let array: PyArrayLikeDyn<'_, f64, AllowTypeChange> = object.extract().map_err(|e| {
        error(format!(
            "`{name}` must be an array of numbers of shape ({length},) or (k, {length}): {e}"
        ))
    })?;
    let shape = array.shape().to_vec();
    let values: Vec<f64> = match array.as_slice() {
        Ok(contiguous) => contiguous.to_vec(),
        Err(_) => array.as_array().iter().copied().collect(),
    };
    shaped(argument, shape, Values::Owned(values), length)
}

/// The values of an array of `shape` as one state's or a batch's argument.
fn shaped(
    argument: Argument,
    shape: Vec<usize>,
    values: Values<'_>,
    length: usize,
) -> PyResult<Given<'_>> {
    let name = argument.name();
    match shape.as_slice() {
        [found] if *found == length => Ok(Given {
            values,
            states: None,
        }),
        [_, found] if *found == length => Ok(Given {
            values,
            states: Some(shape[0]),
        }),
        _ => Err(error(format!(
            "`{name}` has shape {shape:?}; expected ({length},) for one state or (k, {length}) for k states"
        ))),
    }
}

impl Model {
    fn build(description: Arc<Description>, origin: Origin, values: Vec<f64>) -> PyResult<Model> {
        let engine: Box<dyn Engine> = match &origin {
            Origin::Compiled => bind(&description.id, &values)
                .ok_or_else(|| error(format!("model `{}` cannot be bound", description.id)))?,
            Origin::File(_, tapes) => Box::new(TapeEngine::new(tapes.clone(), values.clone())),
        };
        Ok(Model {
            description,
            origin,
            values,
            engine,
        })
    }

    /// The parameters: `base`, with `overrides` (name → value) applied.
    fn overridden(&self, overrides: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<f64>> {
        parameter_values(&self.description, self.values.clone(), overrides)
    }

    /// `quantity` at the given arguments (None for zeros), as arrays.
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        quantity: Quantity,
        objects: &[Option<&Bound<'py, PyAny>>],
    ) -> PyResult<Bound<'py, PyAny>> {
        let n = self.description.coordinates.len();
        let m = self.description.inputs.len();
        let mut given = Vec::new();
        for (argument, object) in quantity.arguments().iter().zip(objects) {
            let length = argument.length(n, m);
            given.push(match object {
                Some(o) => read(*argument, o, length)?,
                None => Given {
                    values: Values::Owned(vec![0.0; length]),
                    states: None,
                },
            });
        }
        let mut states = None;
        for (argument, g) in quantity.arguments().iter().zip(&given) {
            match (states, g.states) {
                (Some((k, first)), Some(j)) if j != k => {
                    return Err(error(format!(
                        "`{first}` holds {k} states but `{}` holds {j}",
                        argument.name()
                    )));
                }
                (None, Some(j)) => states = Some((j, argument.name())),
                _ => {}
            }
        }
        let batch = Batch {
            states: states.map_or(1, |(k, _)| k),
            arguments: given
                .iter()
                .map(|g| (g.values.as_slice(), g.states.is_none()))
                .collect(),
        };
        // the results' arrays, allocated by NumPy (which asks for huge pages for large ones,
        // so that first touching them costs far fewer page faults) and written in place with
        // the lock released
        let arrays: Vec<Bound<'py, PyArrayDyn<f64>>> = quantity
            .results()
            .iter()
            .map(|(_, shape)| {
                let mut dimensions = shape.dimensions(n, m);
                if states.is_some() {
                    dimensions.insert(0, batch.states);
                }
                PyArrayDyn::<f64>::zeros(py, IxDyn(&dimensions), false)
            })
            .collect();
        let mut guards: Vec<_> = arrays.iter().map(|a| a.readwrite()).collect();
        let mut slices: Vec<&mut [f64]> = guards
            .iter_mut()
            .map(|g| g.as_slice_mut().expect("a new array is contiguous"))
            .collect();
        let engine = &*self.engine;
        py.detach(|| engine.run(quantity, &batch, &mut slices))
            .map_err(|f| match states {
                Some(_) => error(format!("state {}: {}", f.state, f.why)),
                None => error(f.why),
            })?;
        let scalars: Vec<Option<f64>> = slices
            .iter()
            .zip(quantity.results())
            .map(|(slice, (_, shape))| {
                (states.is_none() && *shape == Shape::Scalar).then(|| slice[0])
            })
            .collect();
        drop(slices);
        drop(guards);
        let mut results = Vec::new();
        for (array, scalar) in arrays.into_iter().zip(scalars) {
            results.push(match scalar {
                Some(value) => value.into_pyobject(py)?.into_any(),
                None => array.into_any(),
            });
        }
        if results.len() == 1 {
            Ok(results.into_iter().next().expect("one result"))
        } else {
            Ok(PyTuple::new(py, results)?.into_any())
        }
    }
}

/// `base` with `overrides` applied by name; every value finite.
fn parameter_values(
    description: &Description,
    mut values: Vec<f64>,
    overrides: Option<&Bound<'_, PyDict>>,
) -> PyResult<Vec<f64>> {
    let Some(overrides) = overrides else {
        return Ok(values);
    };
    let names: Vec<&str> = description
        .parameters
        .iter()
        .map(|p| p.name.as_str())
        .collect();
    for (key, value) in overrides.iter() {
        let name: String = key.extract()?;
        let Some(i) = names.iter().position(|n| *n == name) else {
            return Err(error(format!(
                "`{name}` is not a parameter of model `{}`; its parameters: {}",
                description.id,
                names.join(", ")
            )));
        };
        let v: f64 = value.extract().map_err(|_| {
            error(format!(
                "parameter `{name}` must be a number, not {}",
                value
                    .get_type()
                    .name()
                    .map_or_else(|_| "?".to_owned(), |n| n.to_string())
            ))
        })?;
        if !v.is_finite() {
            return Err(error(format!(
                "parameter `{name}` must be a finite number, not {v}"
            )));
        }
        values[i] = v;
    }
    Ok(values)
}

#[pymethods]
impl Model {
    /// The model `id` (see `models()`), its parameters at their defaults but for those given
    /// by name.
    #[new]
    #[pyo3(signature = (id, **parameters))]
    fn new(id: &str, parameters: Option<&Bound<'_, PyDict>>) -> PyResult<Model> {
        let ids: Vec<&str> = crane_models::generated::MODELS
            .iter()
            .map(|m| m.id())
            .collect();
        let Some(info) = crane_models::generated::MODELS
            .iter()
            .copied()
            .find(|m| m.id() == id)
        else {
            return Err(error(format!(
                "`{id}` is not a model; the models: {}",
                ids.join(", ")
            )));
        };
        let description = Arc::new(Description::of_compiled(info));
        let defaults = description.parameters.iter().map(|p| p.default).collect();
        let values = parameter_values(&description, defaults, parameters)?;
        Model::build(description, Origin::Compiled, values)
    }

    /// The model of the file at `path`, run through the pipeline now (parse, expand, derive,
    /// simplify) and evaluated from its programs without a compiler; its parameters at the
    /// file's values but for those given by name. A bad file raises CraneError with its line
    /// and column, as `build-tools generate` reports it.
    #[staticmethod]
    #[pyo3(signature = (path, **parameters))]
    fn from_file(
        py: Python<'_>,
        path: std::path::PathBuf,
        parameters: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Model> {
        let shown = path.display().to_string();
        let tapes = py
            .detach(|| {
                let text = crane_diagnostics::fields::read_input(
                    &path,
                    MAX_MODEL_BYTES,
                    "model",
                    "docs/model-language.md",
                )?;
                TapeModel::new(&shown, &text).map_err(|d| d.to_string())
            })
            .map_err(error)?;
        let description = Arc::new(Description::of_file(&tapes.model));
        let defaults = description.parameters.iter().map(|p| p.default).collect();
        let values = parameter_values(&description, defaults, parameters)?;
        Model::build(description, Origin::File(shown, Arc::new(tapes)), values)
    }

    /// The same model with the parameters given by name changed.
    #[pyo3(signature = (**parameters))]
    fn with_parameters(&self, parameters: Option<&Bound<'_, PyDict>>) -> PyResult<Model> {
        Model::build(
            self.description.clone(),
            self.origin.clone(),
            self.overridden(parameters)?,
        )
    }

    /// The model id, its file's stem.
    #[getter]
    fn id(&self) -> &str {
        &self.description.id
    }

    /// One-line description.
    #[getter]
    fn title(&self) -> &str {
        &self.description.title
    }

    /// The paper and equations it comes from.
    #[getter]
    fn source(&self) -> &str {
        &self.description.source
    }

    /// The model file it was read from at run time (`Model.from_file`), or None for a
    /// compiled model.
    #[getter]
    fn file(&self) -> Option<&str> {
        match &self.origin {
            Origin::Compiled => None,
            Origin::File(path, _) => Some(path),
        }
    }

    /// The coordinates in order: name, unit, doc, domain (as written), and its
    /// bounds lower and upper (None where unbounded) with whether each belongs to it.
    #[getter]
    fn coordinates<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        self.description
            .coordinates
            .iter()
            .map(|c| {
                let d = PyDict::new(py);
                d.set_item("name", &c.name)?;
                d.set_item("unit", &c.unit)?;
                d.set_item("doc", &c.doc)?;
                d.set_item("domain", &c.domain.text)?;
                d.set_item("lower", c.domain.lower)?;
                d.set_item("upper", c.domain.upper)?;
                d.set_item("lower_inclusive", c.domain.lower_inclusive)?;
                d.set_item("upper_inclusive", c.domain.upper_inclusive)?;
                Ok(d)
            })
            .collect()
    }

    /// The parameters in order: name, unit, doc, default, and the value this model uses.
    #[getter]
    fn parameters<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        self.description
            .parameters
            .iter()
            .zip(&self.values)
            .map(|(p, v)| {
                let d = PyDict::new(py);
                d.set_item("name", &p.name)?;
                d.set_item("unit", &p.unit)?;
                d.set_item("doc", &p.doc)?;
                d.set_item("default", p.default)?;
                d.set_item("value", *v)?;
                Ok(d)
            })
            .collect()
    }

    /// The inputs in order: name, unit, doc, min and max (None where unbounded).
    #[getter]
    fn inputs<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        self.description
            .inputs
            .iter()
            .map(|i| {
                let d = PyDict::new(py);
                d.set_item("name", &i.name)?;
                d.set_item("unit", &i.unit)?;
                d.set_item("doc", &i.doc)?;
                d.set_item("min", i.min)?;
                d.set_item("max", i.max)?;
                Ok(d)
            })
            .collect()
    }

    /// The parameter values by name.
    #[getter]
    fn parameter_values<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (p, v) in self.description.parameters.iter().zip(&self.values) {
            d.set_item(&p.name, *v)?;
        }
        Ok(d)
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let changed: Vec<String> = self
            .description
            .parameters
            .iter()
            .zip(&self.values)
            .filter(|(p, v)| p.default.to_bits() != v.to_bits())
            .map(|(p, v)| format!(", {}={v:?}", p.name))
            .collect();
        Ok(match &self.origin {
            // ids are letters, digits and underscores, so Python's quotes need no escaping
            Origin::Compiled => format!("Model('{}'{})", self.description.id, changed.concat()),
            Origin::File(path, _) => {
                let quoted = pyo3::types::PyString::new(py, path).repr()?;
                format!("Model.from_file({quoted}{})", changed.concat())
            }
        })
    }

    /// M(q).
    fn mass_matrix<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.evaluate(py, Quantity::MassMatrix, &[Some(q)])
    }

    /// C(q, q̇), the Christoffel form: Ṁ − 2C is skew-symmetric.
    fn coriolis_matrix<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.evaluate(py, Quantity::CoriolisMatrix, &[Some(q), Some(qd)])
    }

    /// G(q) = ∂V/∂q.
    fn gravity_vector<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.evaluate(py, Quantity::GravityVector, &[Some(q)])
    }

    /// (M, C, G) in one pass, sharing their subexpressions.
    fn mass_coriolis_gravity<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.evaluate(py, Quantity::MassCoriolisGravity, &[Some(q), Some(qd)])
    }

    /// Ṁ(q, q̇).
    fn mass_matrix_dot<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.evaluate(py, Quantity::MassMatrixDot, &[Some(q), Some(qd)])
    }

    /// T(q, q̇).
    fn kinetic_energy<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.evaluate(py, Quantity::KineticEnergy, &[Some(q), Some(qd)])
    }

    /// V(q).
    fn potential_energy<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.evaluate(py, Quantity::PotentialEnergy, &[Some(q)])
    }

    /// B(q), n × m.
    fn input_matrix<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.evaluate(py, Quantity::InputMatrix, &[Some(q)])
    }

    /// τ(q, q̇, u) = B(q) u + Q(q, q̇) − ∂D/∂q̇; u defaults to zeros.
    #[pyo3(signature = (q, qd, u = None))]
    fn generalized_forces<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        u: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.evaluate(py, Quantity::GeneralizedForces, &[Some(q), Some(qd), u])
    }

    /// M(q) q̈ + C(q, q̇) q̇ + G(q).
    fn inverse_dynamics<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.evaluate(
            py,
            Quantity::InverseDynamics,
            &[Some(q), Some(qd), Some(qdd)],
        )
    }

    /// (ID, ∂ID/∂q, ∂ID/∂q̇) of the inverse dynamics ID = M q̈ + C q̇ + G.
    fn inverse_dynamics_derivatives<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.evaluate(
            py,
            Quantity::InverseDynamicsDerivatives,
            &[Some(q), Some(qd), Some(qdd)],
        )
    }

    /// q̈ = M⁻¹(τ − C q̇ − G) under generalized forces τ.
    fn forward_dynamics<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.evaluate(
            py,
            Quantity::ForwardDynamics,
            &[Some(q), Some(qd), Some(tau)],
        )
    }

    /// q̈ under the inputs u (τ = τ(q, q̇, u)); u defaults to zeros.
    #[pyo3(signature = (q, qd, u = None))]
    fn forward_dynamics_from_inputs<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        u: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.evaluate(
            py,
            Quantity::ForwardDynamicsFromInputs,
            &[Some(q), Some(qd), u],
        )
    }

    /// (q̈, ∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ = M⁻¹) under generalized forces τ.
    fn forward_dynamics_derivatives<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.evaluate(
            py,
            Quantity::ForwardDynamicsDerivatives,
            &[Some(q), Some(qd), Some(tau)],
        )
    }

    /// (A, B) of ẋ = f(x, u), x = (q, q̇), at (q, q̇, u); q̇ and u default to zeros.
    #[pyo3(signature = (q, qd = None, u = None))]
    fn linearize<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: Option<&Bound<'py, PyAny>>,
        u: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.evaluate(py, Quantity::Linearization, &[Some(q), qd, u])
    }
}
