//! Output of a run: in, a scenario, its trajectory and summary; out, files: the trajectory as
//! CSV (t, q, q̇, u), the summary as JSON and the plots (actuated coordinates, swing
//! coordinates, inputs against time) as SVG.

use crate::metrics::Summary;
use crate::scenario::Scenario;
use crate::simulate::{Trajectory, plant_actuated, plant_input_names};
use plotters::prelude::*;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The trajectory as CSV: a header `t,<q...>,<q_dot...>,u.<input...>`, then one row per sample,
/// numbers printed to round-trip.
pub fn csv(scenario: &Scenario, trajectory: &Trajectory) -> String {
    let mut out = csv_header(scenario).join(",");
    out.push('\n');
    for k in 0..trajectory.t.len() {
        let row = std::iter::once(trajectory.t[k])
            .chain(trajectory.q[k].iter().copied())
            .chain(trajectory.qd[k].iter().copied())
            .chain(trajectory.u[k].iter().copied());
        let cells: Vec<String> = row.map(|v| format!("{v:?}")).collect();
        let _ = writeln!(out, "{}", cells.join(","));
    }
    out
}

/// The columns of the trajectory CSV of `scenario`: `t`, q, q̇ (`<q>_dot`), u (`u.<input>`).
pub fn csv_header(scenario: &Scenario) -> Vec<String> {
    let coordinates = scenario.model.coordinates();
    let mut header = vec!["t".to_owned()];
    header.extend(coordinates.iter().map(|c| c.name.to_owned()));
    header.extend(coordinates.iter().map(|c| format!("{}_dot", c.name)));
    header.extend(
        plant_input_names(scenario.model, &scenario.setup.actuators)
            .iter()
            .map(|name| format!("u.{name}")),
    );
    header
}

/// Points per line in a plot.
const PLOTTED_POINTS: usize = 600;

/// The unit a coordinate in `unit` is plotted in, and the factor to it: angles in degrees,
/// as the papers plot them, the rest as they are.
pub fn plotted_unit(unit: &str) -> (&str, f64) {
    if unit == "rad" {
        ("deg", 180.0 / std::f64::consts::PI)
    } else {
        (unit, 1.0)
    }
}

/// One panel of a plot: which series, in which unit.
pub struct Panel {
    /// The panel's caption.
    pub title: String,
    /// The unit of its vertical axis.
    pub unit: String,
    /// (name, value at each time) of each line.
    pub series: Vec<(String, Vec<f64>)>,
    /// The panel's own times, where they are not the plot's (a staircase of held inputs).
    pub times: Option<Vec<f64>>,
}

/// The plots' panels of a run: coordinates grouped by unit (actuated first), then inputs.
pub(crate) fn panels(scenario: &Scenario, trajectory: &Trajectory) -> Vec<Panel> {
    let coordinates = scenario.model.coordinates();
    let column = |rows: &[Vec<f64>], i: usize, scale: f64| -> Vec<f64> {
        rows.iter().map(|r| r[i] * scale).collect()
    };
    let mut out = Vec::new();
    let driven = plant_actuated(scenario.model, &scenario.setup.actuators);
    // coordinates grouped by unit, actuated first, angles shown in degrees as the papers do
    for actuated in [true, false] {
        let mut units: Vec<&str> = Vec::new();
        for (_, c) in coordinates
            .iter()
            .enumerate()
            .filter(|(i, _)| driven[*i] == actuated)
        {
            if !units.contains(&c.unit) {
                units.push(c.unit);
            }
        }
        for unit in units {
            let (shown, scale) = plotted_unit(unit);
            let series = coordinates
                .iter()
                .enumerate()
                .filter(|(i, c)| driven[*i] == actuated && c.unit == unit)
                .map(|(i, c)| (c.name.to_owned(), column(&trajectory.q, i, scale)))
                .collect();
            let title = if actuated {
                "actuated coordinates"
            } else {
                "swing coordinates"
            };
            out.push(Panel {
                title: title.to_owned(),
                unit: shown.to_owned(),
                series,
                times: None,
            });
        }
    }
    let inputs: Vec<(String, Vec<f64>)> =
        plant_input_names(scenario.model, &scenario.setup.actuators)
            .iter()
            .enumerate()
            .map(|(k, name)| (format!("u.{name}"), column(&trajectory.u, k, 1.0)))
            .collect();
    if !inputs.is_empty() {
        out.push(Panel {
            title: "inputs".to_owned(),
            unit: "N or N m".to_owned(),
            series: inputs,
            times: None,
        });
    }
    out
}

/// The plots of a run as one SVG document: one panel per group of signals, against time.
pub fn svg(scenario: &Scenario, trajectory: &Trajectory) -> Result<String, String> {
    plot(
        &scenario.title,
        &trajectory.t,
        &panels(scenario, trajectory),
    )
}

/// `panels` over the times `t`, stacked in one SVG document under `title`.
pub fn plot(title: &str, t: &[f64], panels: &[Panel]) -> Result<String, String> {
    let height = 260 * panels.len() as u32 + 40;
    let mut document = String::new();
    {
        let root = SVGBackend::with_string(&mut document, (900, height)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let root = root
            .titled(title, ("sans-serif", 16))
            .map_err(|e| e.to_string())?;
        let areas = root.split_evenly((panels.len(), 1));
        let t_end = t.last().copied().unwrap_or(1.0).max(1e-9);
        for (area, panel) in areas.iter().zip(panels) {
            let t = panel.times.as_deref().unwrap_or(t);
            draw_panel(area, panel, t, t_end).map_err(|e| e.to_string())?;
        }
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(document)
}

fn draw_panel<'a>(
    area: &'a DrawingArea<SVGBackend, plotters::coord::Shift>,
    panel: &'a Panel,
    t: &[f64],
    t_end: f64,
) -> Result<(), Box<dyn std::error::Error + 'a>> {
    let (mut low, mut high) = panel
        .series
        .iter()
        .flat_map(|(_, v)| v.iter().copied())
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !low.is_finite() {
        (low, high) = (-1.0, 1.0);
    }
    let pad = ((high - low) * 0.05).max(1e-9);
    let mut chart = ChartBuilder::on(area)
        .caption(
            format!("{} ({})", panel.title, panel.unit),
            ("sans-serif", 14),
        )
        .margin(8)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..t_end, (low - pad)..(high + pad))?;
    chart
        .configure_mesh()
        .x_desc("t (s)")
        .y_desc(panel.unit.as_str())
        .draw()?;
    // a 900-pixel-wide panel shows no more than about 600 points of a line
    let stride = t.len().div_ceil(PLOTTED_POINTS).max(1);
    let keep = |k: &usize| k.is_multiple_of(stride) || *k + 1 == t.len();
    for (k, (name, values)) in panel.series.iter().enumerate() {
        let color = Palette99::pick(k).to_rgba();
        let points = (0..t.len()).filter(keep).map(|i| (t[i], values[i]));
        chart
            .draw_series(LineSeries::new(points, color.stroke_width(2)))?
            .label(name.as_str())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 16, y)], color.stroke_width(2))
            });
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    Ok(())
}

/// Writes `<name>.csv`, `<name>.json` and `<name>.svg` into `dir`; returns their paths.
pub fn write_all(
    dir: &Path,
    scenario: &Scenario,
    trajectory: &Trajectory,
    summary: &Summary,
) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let json = serde_json::to_string_pretty(summary).map_err(|e| e.to_string())? + "\n";
    let files = [
        ("csv", csv(scenario, trajectory)),
        ("json", json),
        ("svg", svg(scenario, trajectory)?),
    ];
    let mut written = Vec::new();
    for (extension, contents) in files {
        let path = dir.join(format!("{}.{extension}", scenario.name));
        std::fs::write(&path, contents).map_err(|e| format!("{}: {e}", path.display()))?;
        written.push(path);
    }
    Ok(written)
}

fn number(v: f64) -> String {
    if v == 0.0 {
        "0".to_owned()
    } else if (1e-3..1e5).contains(&v.abs()) {
        let digits = (4 - 1 - v.abs().log10().floor() as i32).max(0) as usize;
        format!("{v:.digits$}")
    } else {
        format!("{v:.3e}")
    }
}

fn cell(text: &str) -> String {
    text.replace('|', "\\|").replace('\n', " ")
}

/// The markdown section of one run: what it is, where the paper reports it, its plot (at
/// `image`, relative to the document) and a table of the paper's claims with our values.
pub fn markdown_section(scenario: &Scenario, trajectory: &Trajectory, image: &str) -> String {
    let mut out = String::new();
    let source = &scenario.source;
    let _ = writeln!(out, "## {}\n", scenario.title);
    let law = scenario
        .controller
        .as_ref()
        .map_or("open loop".to_owned(), |c| {
            format!("law `{}` ({})", c.law.name, c.law.source)
        });
    let _ = writeln!(
        out,
        "`{}`: model `{}`, {law}. Paper: {}, {}, {}.\n",
        scenario.path.trim_start_matches("./"),
        scenario.model.id(),
        source.paper,
        source.section,
        source.figure
    );
    let _ = writeln!(out, "![{}]({image})\n", scenario.name);
    if let Some(stem) = image.strip_suffix(".svg") {
        let _ = writeln!(
            out,
            "[The crane in 3D]({stem}.html), played back with these plots (written beside the plot by `--html`).\n"
        );
    }
    match &trajectory.ending {
        Ok(()) => {}
        Err(e) => {
            let _ = writeln!(out, "The run ended early {e}.\n");
        }
    }
    for exit in &trajectory.exits {
        let _ = writeln!(
            out,
            "Left the domain (reported, the run went on): {exit}.\n"
        );
    }
    if let Some((first, last)) = trajectory
        .lyapunov
        .as_ref()
        .and_then(|v| v.first().zip(v.last()))
    {
        let _ = writeln!(
            out,
            "The law's Lyapunov function goes from {} to {}.\n",
            number(*first),
            number(*last)
        );
    }
    if scenario.claims.is_empty() {
        let _ = writeln!(
            out,
            "The paper makes no quantitative claim about this run.\n"
        );
        return out;
    }
    let _ = writeln!(
        out,
        "| claim | where | paper | ours | tolerance | verdict | why this tolerance |"
    );
    let _ = writeln!(out, "|---|---|---:|---:|---:|---|---|");
    for claim in &scenario.claims {
        let ours = crate::metrics::claim_value(scenario, trajectory, claim);
        let holds = ours.is_some_and(|v| crate::metrics::comparison_holds(claim, v));
        let compare = match claim.compare {
            crate::scenario::Compare::Within => "±",
            crate::scenario::Compare::AtMost => "≤ +",
            crate::scenario::Compare::AtLeast => "≥ −",
        };
        let _ = writeln!(
            out,
            "| {} ({} of `{}`) | {} | {} | {} | {compare}{} | {} | {} |",
            cell(&claim.text),
            metric_name(claim.metric),
            claim.signal_name,
            cell(&claim.place),
            number(claim.paper),
            ours.map_or("–".to_owned(), number),
            number(claim.tolerance),
            if holds { "agrees" } else { "**disagrees**" },
            cell(&claim.why)
        );
    }
    out.push('\n');
    out
}

fn metric_name(metric: crate::scenario::Metric) -> String {
    use crate::scenario::Metric;
    match metric {
        Metric::Final => "final value".to_owned(),
        Metric::MaxAbs => "largest magnitude".to_owned(),
        Metric::MaxAbsAfter(t) => format!("largest magnitude after {t} s"),
        Metric::Max => "largest".to_owned(),
        Metric::Min => "smallest".to_owned(),
        Metric::SettlingTime(band) => format!("settling time, band {band}"),
        Metric::RmsAfter(t) => format!("rms after {t} s"),
    }
}

/// The document `crane simulate --markdown` writes around the sections.
pub fn markdown_document(sections: &[String]) -> String {
    let mut out = String::from(
        "# Simulations\n\n\
         Written by `cargo run --release --bin crane -- simulate scenarios/*.toml --out docs/simulations \
         --markdown docs/simulations.md --html`; do not edit by hand. Each section is one scenario file: the \
         paper's simulation, its plot (actuated coordinates, swing coordinates in degrees, inputs), a link \
         to its page (the crane in 3D with the plots; the pages are regenerated, not kept, about 1 MB each) and \
         the paper's quantitative claims against what the derived model does. A claim marked \
         **disagrees** is asserted as such by the tests and explained in `docs/errata.md`; the \
         findings are summarised in `docs/simulation-findings.md`.\n\n",
    );
    for section in sections {
        out.push_str(section);
    }
    out.trim_end().to_owned() + "\n"
}
