//! Scenario files: in, the path and text of `scenarios/<name>.toml`; out, a checked
//! [`Scenario`] (model, setup, law, claims) or a [`Diagnostic`] naming file, line and column.
//!
//! The format is documented in `docs/scenarios.md`. Every name is resolved against the model
//! and the law here, so a scenario that reads cannot fail later for a reason the file shows.

use crate::controller::{ControllerSpec, Gains, Law, Models};
use crate::integrate::Tolerances;
use crate::laws;
use crate::simulate::{
    DEFAULT_MAX_EVALUATIONS, Disturbance, Integrator, Noise, OnDomainExit, Setup, is_multiple,
    plant_input_names,
};
use crane_diagnostics::fields::{Fields, Table};
use crane_models::Model;
use crane_models::generated::MODELS;
use crane_ocp::problem::{Predictive, RawPredictive, read_predictive};
use serde::Deserialize;
use std::ops::Range;
use toml::Spanned;

pub use crane_diagnostics::Diagnostic;

/// Where the paper reports the simulation.
#[derive(Clone, Debug, PartialEq)]
pub struct Source {
    /// The paper.
    pub paper: String,
    /// Its section.
    pub section: String,
    /// Its figure(s).
    pub figure: String,
}

/// A quantity computed from a trajectory for a claim.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Metric {
    /// The value at the end.
    Final,
    /// The largest |value|.
    MaxAbs,
    /// The largest |value| from a time on.
    MaxAbsAfter(f64),
    /// The largest value.
    Max,
    /// The smallest value.
    Min,
    /// The first time after which |value − target| stays within the band.
    SettlingTime(f64),
    /// The root mean square from a time on.
    RmsAfter(f64),
}

/// A signal of the trajectory.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Signal {
    /// Coordinate i.
    Coordinate(usize),
    /// Velocity i.
    Velocity(usize),
    /// Plant input i: the model's inputs, then the extra actuators.
    Input(usize),
    /// The plant's generalized force on coordinate i (without disturbances).
    Force(usize),
}

/// How a claim's value is compared with ours.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Compare {
    /// |ours − paper| ≤ tolerance.
    Within,
    /// ours ≤ paper + tolerance.
    AtMost,
    /// ours ≥ paper − tolerance.
    AtLeast,
}

/// A quantitative claim of the paper about the scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct Claim {
    /// The claim in words.
    pub text: String,
    /// Where the paper makes it.
    pub place: String,
    /// What is measured.
    pub metric: Metric,
    /// Of which signal.
    pub signal: Signal,
    /// The signal's name as the file writes it.
    pub signal_name: String,
    /// The paper's value.
    pub paper: f64,
    /// How it is compared.
    pub compare: Compare,
    /// The tolerance of the comparison.
    pub tolerance: f64,
    /// Why that tolerance.
    pub why: String,
    /// Whether the comparison is asserted to hold (`true`) or to fail (`false`).
    pub agrees: bool,
    /// The claim's line in the file.
    pub line: usize,
}

/// A checked scenario.
#[derive(Clone)]
pub struct Scenario {
    /// The file as given.
    pub path: String,
    /// Its stem.
    pub name: String,
    /// One line on what it shows.
    pub title: String,
    /// The model.
    pub model: &'static dyn Model,
    /// Where the paper reports it.
    pub source: Source,
    /// The set point, per coordinate.
    pub target: Vec<f64>,
    /// The law, or `None` for an open-loop run.
    pub controller: Option<ControllerSpec>,
    /// Everything the simulation needs besides model and law.
    pub setup: Setup,
    /// The paper's claims.
    pub claims: Vec<Claim>,
}

/// The most output samples, RK4 steps or law samples a run may take: a file cannot ask for a
/// run that outlasts memory or patience (10⁷ samples of a 7-DOF crane are about 2 GB).
const MAX_COUNT: f64 = 1e7;

/// The tightest relative tolerance: below it the adaptive step shrinks towards what f64
/// resolves and the run crawls.
const MIN_RTOL: f64 = 1e-14;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawScenario {
    title: Spanned<String>,
    model: Spanned<String>,
    source: RawSource,
    actuated: Option<Spanned<Vec<Spanned<String>>>>,
    #[serde(default)]
    parameters: Table,
    #[serde(default)]
    initial: RawInitial,
    #[serde(default)]
    target: RawTarget,
    controller: Option<Spanned<RawController>>,
    #[serde(default)]
    disturbance: Vec<Spanned<RawDisturbance>>,
    noise: Option<Spanned<RawNoise>>,
    simulation: Spanned<RawSimulation>,
    #[serde(default)]
    claims: Vec<Spanned<RawClaim>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSource {
    paper: Spanned<String>,
    section: Spanned<String>,
    figure: Spanned<String>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RawInitial {
    #[serde(default)]
    q: Table,
    #[serde(default)]
    qd: Table,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RawTarget {
    #[serde(default)]
    q: Table,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawController {
    law: Spanned<String>,
    sample_time: Option<Spanned<f64>>,
    gains: Option<Spanned<Table>>,
    #[serde(default)]
    believed: Table,
    #[serde(default)]
    saturation: Table,
    nmpc: Option<Spanned<RawPredictive>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawDisturbance {
    coordinate: Spanned<String>,
    start: Spanned<f64>,
    end: Spanned<f64>,
    value: Spanned<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawNoise {
    std: Table,
    seed: Spanned<i64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSimulation {
    duration: Spanned<f64>,
    integrator: Spanned<String>,
    rtol: Option<Spanned<f64>>,
    atol: Option<Spanned<f64>>,
    step: Option<Spanned<f64>>,
    output_step: Spanned<f64>,
    on_domain_exit: Option<Spanned<String>>,
    max_evaluations: Option<Spanned<i64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawClaim {
    text: Spanned<String>,
    #[serde(rename = "where")]
    place: Spanned<String>,
    metric: Spanned<String>,
    signal: Spanned<String>,
    after: Option<Spanned<f64>>,
    band: Option<Spanned<f64>>,
    paper: Spanned<f64>,
    compare: Option<Spanned<String>>,
    tolerance: Spanned<f64>,
    why: Spanned<String>,
    verdict: Spanned<String>,
}

struct Reader<'a> {
    fields: Fields<'a>,
    /// Byte offset of the start of each line, so a claim's line is a binary search and a
    /// file of thousands of claims reads in linear time.
    line_starts: Vec<usize>,
}

impl<'a> std::ops::Deref for Reader<'a> {
    type Target = Fields<'a>;
    fn deref(&self) -> &Fields<'a> {
        &self.fields
    }
}

impl<'a> Reader<'a> {
    fn new(path: &'a str, text: &'a str) -> Self {
        let line_starts = std::iter::once(0)
            .chain(text.match_indices('\n').map(|(i, _)| i + 1))
            .collect();
        Reader {
            fields: Fields::new(path, text),
            line_starts,
        }
    }

    /// The 1-based line of byte `offset`.
    fn line_of(&self, offset: usize) -> usize {
        self.line_starts.partition_point(|&start| start <= offset)
    }
}

/// Reads the scenario file `path` (shown as given) with contents `text`: the sections in
/// file order, each by a function of its own, later ones checked against earlier ones.
pub fn parse_scenario(path: &str, text: &str) -> Result<Scenario, Diagnostic> {
    let r = Reader::new(path, text);
    let raw: RawScenario = toml::from_str(text).map_err(|e| {
        let span = e.span().unwrap_or(0..0);
        r.err(span, e.message().trim_end().to_owned())
    })?;
    let model = read_model(&r, &raw.model)?;
    let names = Names::of(model);
    let actuators = read_actuators(&r, &names, raw.actuated.as_ref())?;
    let actuated = plant_input_names(model, &actuators);
    let defaults: Vec<f64> = model.parameters().iter().map(|p| p.default).collect();
    let params = r.values(
        &raw.parameters,
        &names.parameters,
        &names.parameter_of,
        defaults,
    )?;
    let (q0, qd0) = read_initial(&r, &names, &raw.initial)?;
    if let Some(list) = &raw.actuated {
        check_extra_actuators(&r, model, &params, &q0, list, &actuators)?;
    }
    let target = r.values(
        &raw.target.q,
        &names.coordinates,
        &names.coordinate_of,
        vec![0.0; names.n()],
    )?;
    check_in_domain(
        &r,
        &names,
        &raw.target.q,
        &target,
        "in the target: a law cannot steer the crane where the model does not hold",
    )?;
    let run = read_simulation(&r, raw.simulation.get_ref())?;
    let control = match &raw.controller {
        None => Control::open_loop(actuated.len()),
        Some(c) => read_controller(&r, &names, &params, &target, &actuators, &actuated, &run, c)?,
    };
    let disturbances = raw
        .disturbance
        .iter()
        .map(|d| read_disturbance(&r, &names, d.get_ref()))
        .collect::<Result<Vec<_>, _>>()?;
    let noise = match &raw.noise {
        None => None,
        Some(noise) => Some(read_noise(&r, &names, control.sample_time, noise)?),
    };
    let claims = raw
        .claims
        .iter()
        .map(|c| read_claim(&r, c, &names.coordinates, &actuated, run.duration))
        .collect::<Result<Vec<_>, _>>()?;
    let name = std::path::Path::new(path)
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("")
        .to_owned();
    Ok(Scenario {
        path: path.to_owned(),
        name,
        title: r.text(&raw.title, "title")?,
        model,
        source: Source {
            paper: r.text(&raw.source.paper, "paper")?,
            section: r.text(&raw.source.section, "section")?,
            figure: r.text(&raw.source.figure, "figure")?,
        },
        target,
        controller: control.spec,
        setup: Setup {
            params,
            q0,
            qd0,
            duration: run.duration,
            integrator: run.integrator,
            output_step: run.output_step,
            sample_time: control.sample_time,
            actuators,
            saturation: control.saturation,
            disturbances,
            noise,
            on_domain_exit: run.on_domain_exit,
            max_evaluations: run.max_evaluations,
        },
        claims,
    })
}

/// The names of a model that a scenario refers to, and how messages call them.
struct Names {
    model: &'static dyn Model,
    coordinates: Vec<&'static str>,
    parameters: Vec<&'static str>,
    coordinate_of: String,
    parameter_of: String,
}

impl Names {
    fn of(model: &'static dyn Model) -> Names {
        Names {
            model,
            coordinates: model.coordinates().iter().map(|c| c.name).collect(),
            parameters: model.parameters().iter().map(|p| p.name).collect(),
            coordinate_of: format!("a coordinate of `{}`", model.id()),
            parameter_of: format!("a parameter of `{}`", model.id()),
        }
    }

    fn n(&self) -> usize {
        self.coordinates.len()
    }
}

/// `model = "..."`: a model of the registry.
fn read_model(r: &Reader, name: &Spanned<String>) -> Result<&'static dyn Model, Diagnostic> {
    let wanted = name.get_ref();
    MODELS
        .iter()
        .copied()
        .find(|m| m.id() == wanted)
        .ok_or_else(|| {
            let ids: Vec<&str> = MODELS.iter().map(|m| m.id()).collect();
            let why = format!(
                "no model `{wanted}`{}",
                suggestion(wanted, &ids, "crane list")
            );
            r.err(name.span(), why)
        })
}

/// `actuated = [...]`: the coordinates the scenario adds an actuator on (a paper that puts a
/// torque on a coordinate the model leaves free), each once and none the model drives.
fn read_actuators(
    r: &Reader,
    names: &Names,
    list: Option<&Spanned<Vec<Spanned<String>>>>,
) -> Result<Vec<usize>, Diagnostic> {
    let mut actuators: Vec<usize> = Vec::new();
    for key in list.iter().flat_map(|list| list.get_ref()) {
        let i = r.index_of(key, &names.coordinates, &names.coordinate_of)?;
        if actuators.contains(&i) {
            return Err(r.err(key.span(), format!("`{}` is listed twice", key.get_ref())));
        }
        if let Some(input) = names.model.inputs().iter().find(|u| u.acts_on == Some(i)) {
            let why = format!(
                "`{}` is already driven by the model's input `{}`; an extra actuator on it would make its actuation ambiguous",
                key.get_ref(),
                input.name
            );
            return Err(r.err(key.span(), why));
        }
        actuators.push(i);
    }
    Ok(actuators)
}

/// `[initial]`: q inside the domains, and q̇.
fn read_initial(
    r: &Reader,
    names: &Names,
    initial: &RawInitial,
) -> Result<(Vec<f64>, Vec<f64>), Diagnostic> {
    let n = names.n();
    let q0 = r.values(
        &initial.q,
        &names.coordinates,
        &names.coordinate_of,
        vec![0.0; n],
    )?;
    let qd0 = r.values(
        &initial.qd,
        &names.coordinates,
        &names.coordinate_of,
        vec![0.0; n],
    )?;
    check_in_domain(r, names, &initial.q, &q0, "in the initial state")?;
    Ok((q0, qd0))
}

/// Every coordinate the table gives lies in its domain.
fn check_in_domain(
    r: &Reader,
    names: &Names,
    table: &Table,
    values: &[f64],
    what: &str,
) -> Result<(), Diagnostic> {
    for (key, _) in table {
        let i = r.index_of(key, &names.coordinates, &names.coordinate_of)?;
        let info = &names.model.coordinates()[i];
        if !info.domain.contains(values[i]) {
            let why = format!(
                "{} = {} is outside its domain {} ({what})",
                info.name, values[i], info.domain.text
            );
            return Err(r.err(key.span(), why));
        }
    }
    Ok(())
}

/// An extra actuator whose force the model's inputs can already produce at the start would
/// make the plant's inputs ambiguous.
fn check_extra_actuators(
    r: &Reader,
    model: &dyn Model,
    params: &[f64],
    q0: &[f64],
    list: &Spanned<Vec<Spanned<String>>>,
    actuators: &[usize],
) -> Result<(), Diagnostic> {
    let Ok(input) = model.input_matrix(params, q0) else {
        return Ok(());
    };
    let n = q0.len();
    let mut columns: Vec<Vec<f64>> = input
        .column_iter()
        .map(|c| c.iter().copied().collect())
        .collect();
    for (key, &i) in list.get_ref().iter().zip(actuators) {
        columns.push((0..n).map(|k| if k == i { 1.0 } else { 0.0 }).collect());
        if dependent_last(&columns) {
            let why = format!(
                "`{}` is already driven by the model's inputs at the start (its unit force is a combination of their columns of B); an extra actuator on it would make its actuation ambiguous",
                key.get_ref()
            );
            return Err(r.err(key.span(), why));
        }
    }
    Ok(())
}

/// `[simulation]`, checked.
struct Run {
    duration: f64,
    output_step: f64,
    integrator: Integrator,
    on_domain_exit: OnDomainExit,
    max_evaluations: usize,
}

/// `[simulation]`: a run whose output grid ends at its end, that fits in memory, and whose
/// integrator can resolve its tolerances.
fn read_simulation(r: &Reader, simulation: &RawSimulation) -> Result<Run, Diagnostic> {
    let duration = r.positive(&simulation.duration, "duration")?;
    let output_step = r.positive(&simulation.output_step, "output_step")?;
    if output_step > duration {
        return Err(r.err(
            simulation.output_step.span(),
            "output_step is longer than the run",
        ));
    }
    if duration / output_step > MAX_COUNT {
        let why = format!(
            "duration / output_step is {:.3e} samples; at most {MAX_COUNT:.0e} are kept in memory",
            duration / output_step
        );
        return Err(r.err(simulation.output_step.span(), why));
    }
    if !is_multiple(duration, output_step) {
        let why = format!(
            "duration {duration} s is not a whole number of output steps of {output_step} s: the output grid must end where the run does"
        );
        return Err(r.err(simulation.duration.span(), why));
    }
    let integrator = match r.choice(&simulation.integrator, &["dopri5", "rk4"], "an integrator")? {
        "dopri5" => read_dormand_prince(r, simulation)?,
        _ => read_rk4(r, simulation, duration, output_step)?,
    };
    let on_domain_exit = match &simulation.on_domain_exit {
        None => OnDomainExit::Stop,
        Some(v) => match r.choice(v, &["stop", "report"], "a domain-exit rule")? {
            "stop" => OnDomainExit::Stop,
            _ => OnDomainExit::Report,
        },
    };
    let max_evaluations = match &simulation.max_evaluations {
        None => DEFAULT_MAX_EVALUATIONS,
        Some(v) => {
            let limit = *v.get_ref();
            if !(1..=MAX_EVALUATIONS).contains(&limit) {
                return Err(r.err(
                    v.span(),
                    format!("max_evaluations must lie in [1, {MAX_EVALUATIONS}]"),
                ));
            }
            limit as usize
        }
    };
    Ok(Run {
        duration,
        output_step,
        integrator,
        on_domain_exit,
        max_evaluations,
    })
}

/// The most evaluations a file may allow: about an hour of the largest model.
const MAX_EVALUATIONS: i64 = 2_000_000_000;

fn read_dormand_prince(r: &Reader, simulation: &RawSimulation) -> Result<Integrator, Diagnostic> {
    if let Some(step) = &simulation.step {
        return Err(r.err(
            step.span(),
            "`step` is for rk4; dopri5 chooses its own steps",
        ));
    }
    let tolerance = |v: &Option<Spanned<f64>>, name: &str| match v {
        Some(v) => r.positive(v, name),
        None => Err(r.err(
            simulation.integrator.span(),
            format!("dopri5 needs `{name}`"),
        )),
    };
    let rtol = tolerance(&simulation.rtol, "rtol")?;
    if !(MIN_RTOL..1.0).contains(&rtol) {
        let span = simulation.rtol.as_ref().map_or(0..0, |v| v.span());
        let why = format!(
            "rtol must lie in [{MIN_RTOL:e}, 1): f64 cannot keep a step's error below {MIN_RTOL:e} of the state"
        );
        return Err(r.err(span, why));
    }
    Ok(Integrator::DormandPrince(Tolerances {
        rtol,
        atol: tolerance(&simulation.atol, "atol")?,
    }))
}

fn read_rk4(
    r: &Reader,
    simulation: &RawSimulation,
    duration: f64,
    output_step: f64,
) -> Result<Integrator, Diagnostic> {
    if let Some(v) = simulation.rtol.as_ref().or(simulation.atol.as_ref()) {
        return Err(r.err(v.span(), "rtol and atol are for dopri5; rk4 takes `step`"));
    }
    let step = match &simulation.step {
        Some(v) => r.positive(v, "step")?,
        None => return Err(r.err(simulation.integrator.span(), "rk4 needs `step`")),
    };
    if !is_multiple(output_step, step) {
        return Err(r.err(
            simulation.output_step.span(),
            format!("output_step must be a whole number of rk4 steps of {step} s"),
        ));
    }
    if duration / step > MAX_COUNT {
        let why = format!(
            "duration / step is {:.3e} steps; at most {MAX_COUNT:.0e}",
            duration / step
        );
        return Err(r.err(simulation.step.as_ref().map_or(0..0, |v| v.span()), why));
    }
    Ok(Integrator::RungeKutta4 { step })
}

/// `[controller]`, checked: the law, when it is sampled, and the input limits.
struct Control {
    spec: Option<ControllerSpec>,
    sample_time: Option<f64>,
    saturation: Vec<Option<f64>>,
}

impl Control {
    fn open_loop(inputs: usize) -> Control {
        Control {
            spec: None,
            sample_time: None,
            saturation: vec![None; inputs],
        }
    }
}

/// `[controller]`: a law of this model with all its gains, believed parameters, limits on
/// the plant's inputs, a sample time on the integrator's grid, and a law that can be built.
#[allow(clippy::too_many_arguments)]
fn read_controller(
    r: &Reader,
    names: &Names,
    params: &[f64],
    target: &[f64],
    actuators: &[usize],
    actuated: &[&str],
    run: &Run,
    spanned: &Spanned<RawController>,
) -> Result<Control, Diagnostic> {
    let c = spanned.get_ref();
    let model = names.model;
    let model_name = model.id();
    let law = laws::find(c.law.get_ref()).ok_or_else(|| {
        let all: Vec<&str> = laws::all().map(|l| l.name).collect();
        let name = c.law.get_ref();
        r.err(
            c.law.span(),
            format!("no law `{name}`{}", suggestion(name, &all, "crane laws")),
        )
    })?;
    if !law.models.includes(model) {
        let why = match law.models {
            Models::Only(ids) => format!(
                "law `{}` controls {}, not `{model_name}`",
                law.name,
                ids.iter()
                    .map(|m| format!("`{m}`"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            Models::Any => format!(
                "law `{}` controls a model through its inputs, and `{model_name}` has none",
                law.name
            ),
        };
        return Err(r.err(c.law.span(), why));
    }
    let gain_names = law.gains.names(model);
    let gains = read_gains(r, law, &gain_names, c.gains.as_ref(), spanned.span())?;
    let believed = r.values(
        &c.believed,
        &names.parameters,
        &names.parameter_of,
        params.to_vec(),
    )?;
    let predictive = match (&law.gains, &c.nmpc) {
        (Gains::Predictive, Some(table)) => Some(read_predictive(
            r.fields,
            table.get_ref(),
            model,
            &believed,
            target,
            table.span(),
        )?),
        (Gains::Predictive, None) => {
            let why = format!(
                "law `{}` needs its problem in [controller.nmpc] (docs/scenarios.md)",
                law.name
            );
            return Err(r.err(c.law.span(), why));
        }
        (_, Some(table)) => {
            let why = format!(
                "[controller.nmpc] is the problem of law `nmpc`; law `{}` takes none",
                law.name
            );
            return Err(r.err(table.span(), why));
        }
        (_, None) => None,
    };
    let mut saturation = vec![None; actuated.len()];
    for (key, value) in &c.saturation {
        let actuated_of = format!("an input of this plant of `{model_name}`");
        let i = r.index_of(key, actuated, &actuated_of)?;
        saturation[i] = Some(r.positive(value, "a saturation limit")?);
    }
    let sample_time = match &c.sample_time {
        None => None,
        Some(ts) => read_sample_time(r, ts, run)?,
    };
    if let Some(p) = &predictive {
        check_predictive_sample_time(r, c, spanned.span(), p, sample_time)?;
    }
    let spec = ControllerSpec {
        law,
        gains,
        gain_names,
        believed,
        predictive,
    };
    // a law that cannot be built for this plant (another input set, a target it cannot
    // hold, a design with no solution) is the file's mistake: say so where the law is named
    if let Err(why) = laws::build(&spec, model, target, actuators) {
        return Err(r.err(c.law.span(), format!("law `{}`: {why}", law.name)));
    }
    Ok(Control {
        spec: Some(spec),
        sample_time,
        saturation,
    })
}

/// A receding-horizon law is sampled once per interval of its plan, so that the shifted plan
/// starts the next sample.
fn check_predictive_sample_time(
    r: &Reader,
    c: &RawController,
    controller: Range<usize>,
    predictive: &Predictive,
    sample_time: Option<f64>,
) -> Result<(), Diagnostic> {
    let interval = predictive.problem.horizon.interval();
    let span = c.sample_time.as_ref().map_or(controller, |t| t.span());
    match sample_time {
        Some(ts) if (ts - interval).abs() <= 1e-9 * interval => Ok(()),
        Some(ts) => Err(r.err(
            span,
            format!(
                "sample_time {ts} s differs from the plan's interval {interval} s (horizon duration / intervals): NMPC applies one interval of its plan per sample"
            ),
        )),
        None => Err(r.err(
            span,
            format!(
                "NMPC is a sampled law: give sample_time = {interval} s, the plan's interval"
            ),
        )),
    }
}

/// `sample_time`: 0 for a continuous law, else a whole number of RK4 steps.
fn read_sample_time(r: &Reader, ts: &Spanned<f64>, run: &Run) -> Result<Option<f64>, Diagnostic> {
    let value = r.finite(ts, "sample_time")?;
    if value < 0.0 {
        return Err(r.err(ts.span(), "sample_time must not be negative"));
    }
    if value == 0.0 {
        return Ok(None);
    }
    if run.duration / value > MAX_COUNT {
        let why = format!(
            "duration / sample_time is {:.3e} samples; at most {MAX_COUNT:.0e}",
            run.duration / value
        );
        return Err(r.err(ts.span(), why));
    }
    if let Integrator::RungeKutta4 { step } = run.integrator
        && !is_multiple(value, step)
    {
        let why = format!("sample_time must be a whole number of rk4 steps of {step} s");
        return Err(r.err(ts.span(), why));
    }
    Ok(Some(value))
}

/// `[[disturbance]]`: a constant generalized force on a coordinate over a time window.
fn read_disturbance(
    r: &Reader,
    names: &Names,
    d: &RawDisturbance,
) -> Result<Disturbance, Diagnostic> {
    let coordinate = r.index_of(&d.coordinate, &names.coordinates, &names.coordinate_of)?;
    let start = r.finite(&d.start, "start")?;
    let end = r.finite(&d.end, "end")?;
    if start < 0.0 || end <= start {
        return Err(r.err(d.end.span(), "a disturbance needs 0 <= start < end"));
    }
    Ok(Disturbance {
        coordinate,
        start,
        end,
        value: r.finite(&d.value, "value")?,
    })
}

/// `[noise]`: one draw per sample of a sampled law.
fn read_noise(
    r: &Reader,
    names: &Names,
    sample_time: Option<f64>,
    spanned: &Spanned<RawNoise>,
) -> Result<Noise, Diagnostic> {
    if sample_time.is_none() {
        return Err(r.err(
            spanned.span(),
            "measurement noise needs a sampled law (controller.sample_time > 0): one draw per sample",
        ));
    }
    let spec = spanned.get_ref();
    let std = r.values(
        &spec.std,
        &names.coordinates,
        &names.coordinate_of,
        vec![0.0; names.n()],
    )?;
    for (key, value) in &spec.std {
        if *value.get_ref() < 0.0 {
            return Err(r.err(key.span(), "a standard deviation must not be negative"));
        }
    }
    let seed = *spec.seed.get_ref();
    if seed < 0 {
        return Err(r.err(spec.seed.span(), "the seed must not be negative"));
    }
    Ok(Noise {
        std,
        seed: seed as u64,
    })
}

/// Whether the last of `columns` is a linear combination of the others, by Gram–Schmidt with
/// a tolerance relative to its norm.
fn dependent_last(columns: &[Vec<f64>]) -> bool {
    let mut basis: Vec<Vec<f64>> = Vec::new();
    for (k, column) in columns.iter().enumerate() {
        let mut v = column.clone();
        let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        for e in &basis {
            let p: f64 = v.iter().zip(e).map(|(a, b)| a * b).sum();
            v.iter_mut().zip(e).for_each(|(a, b)| *a -= p * b);
        }
        let rest = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        if rest <= 1e-9 * norm || !rest.is_finite() {
            if k + 1 == columns.len() {
                return true;
            }
            continue;
        }
        basis.push(v.iter().map(|x| x / rest).collect());
    }
    false
}

/// "; did you mean `x`?" for the closest name within three edits, else where to look: a list
/// of every model in a message would change with every model added.
fn suggestion(name: &str, names: &[&str], command: &str) -> String {
    match crane_diagnostics::closest(name, names.iter().copied(), 3) {
        Some(n) => format!("; did you mean `{n}`?"),
        None => format!(" (`{command}` shows them all)"),
    }
}

fn read_gains(
    r: &Reader,
    law: &'static Law,
    names: &[String],
    gains: Option<&Spanned<Table>>,
    controller: Range<usize>,
) -> Result<Vec<f64>, Diagnostic> {
    let empty = Table::new();
    let (table, span) = match gains {
        Some(g) => (g.get_ref(), g.span()),
        None => (&empty, controller),
    };
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    // a law whose gains follow the model may have none for this one: its build says why
    if names.is_empty()
        && !matches!(law.gains, Gains::PerModel { .. })
        && let Some(g) = gains
    {
        let why = format!("law `{}` takes no gains", law.name);
        return Err(r.err(g.span(), why));
    }
    let mut values = vec![f64::NAN; names.len()];
    for (key, value) in table {
        let what = format!("a gain of law `{}`", law.name);
        let i = r.index_of(key, &names, &what)?;
        values[i] = r.finite(value, &format!("gain `{}`", key.get_ref()))?;
    }
    let missing: Vec<&str> = names
        .iter()
        .zip(&values)
        .filter(|(_, v)| v.is_nan())
        .map(|(g, _)| *g)
        .collect();
    if missing.is_empty() {
        Ok(values)
    } else {
        Err(r.err(
            span,
            format!("law `{}` needs the gains: {}", law.name, missing.join(", ")),
        ))
    }
}

fn read_claim(
    r: &Reader,
    spanned: &Spanned<RawClaim>,
    coordinates: &[&str],
    actuated: &[&str],
    duration: f64,
) -> Result<Claim, Diagnostic> {
    let c = spanned.get_ref();
    let signal_name = c.signal.get_ref().clone();
    let signal = if let Some(input) = signal_name.strip_prefix("u.") {
        match actuated.iter().position(|a| *a == input) {
            Some(i) => Signal::Input(i),
            None => {
                let why = format!(
                    "`{input}` is not an input of this plant; the inputs are: {}",
                    actuated
                        .iter()
                        .map(|a| format!("u.{a}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                );
                return Err(r.err(c.signal.span(), why));
            }
        }
    } else if let Some(i) = signal_name
        .strip_prefix("tau.")
        .and_then(|base| coordinates.iter().position(|n| *n == base))
    {
        Signal::Force(i)
    } else if let Some(i) = coordinates.iter().position(|n| *n == signal_name) {
        Signal::Coordinate(i)
    } else if let Some(i) = signal_name
        .strip_suffix("_dot")
        .and_then(|base| coordinates.iter().position(|n| *n == base))
    {
        Signal::Velocity(i)
    } else {
        let why = format!(
            "`{signal_name}` is not a signal; expected a coordinate ({}), its velocity (`<name>_dot`), an input (`u.<input>`) or the generalized force on a coordinate (`tau.<coordinate>`)",
            coordinates.join(", ")
        );
        return Err(r.err(c.signal.span(), why));
    };
    let metrics = [
        "final",
        "max_abs",
        "max_abs_after",
        "max",
        "min",
        "settling_time",
        "rms_after",
    ];
    let metric_name = r.choice(&c.metric, &metrics, "a metric")?;
    let after = |name: &str| match &c.after {
        Some(v) => {
            let t = r.finite(v, "after")?;
            if (0.0..duration).contains(&t) {
                Ok(t)
            } else {
                Err(r.err(v.span(), format!("`after` must lie in [0, {duration}) s")))
            }
        }
        None => Err(r.err(c.metric.span(), format!("`{name}` needs `after` (s)"))),
    };
    let metric = match metric_name {
        "final" => Metric::Final,
        "max_abs" => Metric::MaxAbs,
        "max_abs_after" => Metric::MaxAbsAfter(after(metric_name)?),
        "max" => Metric::Max,
        "min" => Metric::Min,
        "rms_after" => Metric::RmsAfter(after(metric_name)?),
        _ => match &c.band {
            Some(v) => Metric::SettlingTime(r.positive(v, "band")?),
            None => return Err(r.err(c.metric.span(), "`settling_time` needs `band`")),
        },
    };
    let takes_after = matches!(metric, Metric::MaxAbsAfter(_) | Metric::RmsAfter(_));
    if let (false, Some(v)) = (takes_after, &c.after) {
        return Err(r.err(v.span(), format!("`after` is not used by `{metric_name}`")));
    }
    if let (false, Some(v)) = (matches!(metric, Metric::SettlingTime(_)), &c.band) {
        return Err(r.err(v.span(), format!("`band` is not used by `{metric_name}`")));
    }
    let compare = match &c.compare {
        None => Compare::Within,
        Some(v) => match r.choice(v, &["within", "at_most", "at_least"], "a comparison")? {
            "within" => Compare::Within,
            "at_most" => Compare::AtMost,
            _ => Compare::AtLeast,
        },
    };
    let tolerance = r.finite(&c.tolerance, "tolerance")?;
    if tolerance < 0.0 {
        return Err(r.err(c.tolerance.span(), "tolerance must not be negative"));
    }
    let agrees = r.choice(&c.verdict, &["agrees", "disagrees"], "a verdict")? == "agrees";
    Ok(Claim {
        text: r.text(&c.text, "text")?,
        place: r.text(&c.place, "where")?,
        metric,
        signal,
        signal_name,
        paper: r.finite(&c.paper, "paper")?,
        compare,
        tolerance,
        why: r.text(&c.why, "why")?,
        agrees,
        line: r.line_of(spanned.span().start),
    })
}

impl Scenario {
    /// The scenario's law, built for its model, target and plant inputs; u = 0 without one.
    pub fn law(&self) -> Result<Box<dyn crate::controller::Controller>, String> {
        match &self.controller {
            Some(spec) => laws::build(spec, self.model, &self.target, &self.setup.actuators)
                .map_err(|why| format!("law `{}`: {why}", spec.law.name)),
            None => Ok(Box::new(laws::OpenLoop)),
        }
    }
}

/// The largest scenario file read: far beyond any run a paper describes (a file of 10⁵
/// claims is about 30 MB), small enough that a mistaken path cannot fill memory.
pub const MAX_SCENARIO_BYTES: u64 = 64 << 20;

/// Reads the scenario file at `path`: a regular file (a FIFO or a device is refused, not
/// read) of at most [`MAX_SCENARIO_BYTES`].
pub fn read_scenario(path: &std::path::Path) -> Result<Scenario, String> {
    let text = crane_diagnostics::fields::read_input(
        path,
        MAX_SCENARIO_BYTES,
        "scenario",
        "docs/scenarios.md",
    )?;
    parse_scenario(&path.display().to_string(), &text).map_err(|d| d.to_string())
}
