//! The view of a run: in, a scenario, its trajectory and summary; out, one self-contained HTML
//! page that draws the crane in 3D from the model's `[visual]` points at every drawn sample,
//! plays it back, and shows the run's plots (linked to the animation time) and claims.
//!
//! The page script (three.js and uPlot with the page's own code, bundled from `viewer/` at
//! pinned versions) and its style are inlined, so the page opens from disk with no network
//! and no server. Samples are decimated for drawing only; the CSV beside the page holds them
//! all. [`animation`] draws the same scene as an animated GIF.

pub mod animation;
pub mod recorded;

use crate::metrics::Summary;
use crate::report::{Panel, panels};
use crate::scenario::Scenario;
use crate::simulate::Trajectory;
use crane_models::runtime::visual::{Shape, Size};
use std::fmt::Write as _;

/// The page script: three.js, uPlot and `viewer/src/view.js`, bundled by `viewer/build.mjs`.
const SCRIPT: &str = include_str!("assets/viewer.js");
/// The page style: uPlot's and `viewer/src/view.css`.
const STYLE: &str = include_str!("assets/viewer.css");

/// The most animation frames a page holds: a 400 s run at 15 frames per second.
pub const MAX_FRAMES: usize = 6000;
/// Frames per simulated second, at most, before [`MAX_FRAMES`] thins them further.
pub const FRAMES_PER_SECOND: f64 = 30.0;
/// The most samples per plotted line.
pub const MAX_PLOTTED: usize = 2000;

/// How a run ended and what it says of the paper's claims, as its page shows them.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// The law, `None` for an open-loop run.
    pub law: Option<String>,
    /// Why the run ended before its end, if it did.
    pub ended_early: Option<String>,
    /// The claims with our values.
    pub claims: Vec<ClaimRow>,
}

/// One row of a page's claims table.
#[derive(Clone, Debug, PartialEq)]
pub struct ClaimRow {
    /// The claim in words.
    pub text: String,
    /// Where the paper makes it.
    pub place: String,
    /// The paper's value.
    pub paper: f64,
    /// Ours, where the run gives one.
    pub ours: Option<f64>,
    /// Whether the comparison holds.
    pub holds: bool,
    /// What the scenario file records: `agrees` or `disagrees`.
    pub expected: String,
}

impl Outcome {
    /// The outcome of a run just made.
    pub fn of(summary: &Summary) -> Outcome {
        Outcome {
            law: summary.law.map(str::to_owned),
            ended_early: summary.error.clone(),
            claims: summary
                .claims
                .iter()
                .map(|c| ClaimRow {
                    text: c.text.clone(),
                    place: c.place.clone(),
                    paper: c.paper,
                    ours: c.ours,
                    holds: c.holds,
                    expected: c.expected.to_owned(),
                })
                .collect(),
        }
    }
}

/// The page of one run.
pub fn page(
    scenario: &Scenario,
    trajectory: &Trajectory,
    outcome: &Outcome,
) -> Result<String, String> {
    let (run, drawn) = run_json(scenario, trajectory)?;
    let mut out = String::with_capacity(SCRIPT.len() + run.len() + 16_384);
    let title = escape(&scenario.title);
    let law = outcome.law.as_deref().unwrap_or("open loop");
    let source = &scenario.source;
    let _ = write!(
        out,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>{title}</title>\n<style>\n{STYLE}</style>\n</head>\n<body>\n\
         <h1>{title}</h1>\n<p class=\"subtitle\">{} · {} · {}</p>\n",
        escape(scenario.model.id()),
        escape(law),
        escape(&format!(
            "{}, {}, {}",
            source.paper, source.section, source.figure
        )),
    );
    out.push_str(
        "<div id=\"scene\"><div id=\"scene-status\"></div></div>\n\
         <div class=\"controls\"><button id=\"play\" type=\"button\">Play</button>\
         <label>speed <select id=\"speed\"></select></label>\
         <input id=\"scrubber\" type=\"range\" aria-label=\"time\"><span id=\"clock\"></span></div>\n",
    );
    if let Err(e) = &trajectory.ending {
        let _ = writeln!(
            out,
            "<p class=\"note\">The run ended early: {}</p>",
            escape(&e.to_string())
        );
    }
    out.push_str("<h2>Plots</h2>\n<p class=\"note\">Click a plot to show the crane at that time.</p>\n<div id=\"plots\"></div>\n");
    out.push_str(&claims_table(&outcome.claims));
    let _ = writeln!(
        out,
        "<p class=\"note\">Drawn from {} of the run's {} samples; the CSV beside this page holds them all.</p>",
        drawn,
        trajectory.t.len()
    );
    // `<` never stands outside a JSON string, so escaping it keeps `</script>` out of the data
    let _ = writeln!(
        out,
        "<script id=\"crane-run\" type=\"application/json\">{}</script>",
        run.replace('<', "\\u003c")
    );
    let _ = writeln!(out, "<script>\n{SCRIPT}</script>\n</body>\n</html>");
    Ok(out)
}

/// The run as the page script reads it (the scene, the drawn frames, the plots), and the
/// number of frames drawn.
fn run_json(scenario: &Scenario, trajectory: &Trajectory) -> Result<(String, usize), String> {
    let model = scenario.model;
    let params = &scenario.setup.params;
    let scene = model.visual_scene();
    let frames = frame_indices(&trajectory.t);
    let mut t = Vec::with_capacity(frames.len());
    let mut xyz = Vec::with_capacity(frames.len() * scene.points.len() * 3);
    for &k in &frames {
        let points = model
            .visual_positions(params, &trajectory.q[k])
            .map_err(|e| format!("the view's points at t = {} s: {e}", trajectory.t[k]))?;
        if let Some(bad) = points.iter().find(|x| !x.is_finite()) {
            return Err(format!(
                "the view's points at t = {} s are not finite ({bad}); the page would draw nothing there",
                trajectory.t[k]
            ));
        }
        t.push(trajectory.t[k]);
        xyz.extend(points.iter().copied());
    }
    let size = |s: Size| s.value(params);
    let links: Vec<serde_json::Value> = scene
        .links
        .iter()
        .map(|l| {
            serde_json::json!({
                "name": l.name,
                "from": l.from,
                "to": l.to,
                "kind": l.kind.as_str(),
                "radius": l.radius.and_then(size),
            })
        })
        .collect();
    let bodies: Vec<serde_json::Value> = scene
        .bodies
        .iter()
        .map(|b| {
            let (shape, sizes): (&str, Option<Vec<Option<f64>>>) = match b.shape {
                Shape::Sphere(r) => ("sphere", r.map(|r| vec![size(r)])),
                Shape::Box(s) => ("box", s.map(|s| s.iter().map(|&x| size(x)).collect())),
                Shape::Cylinder(s) => ("cylinder", s.map(|s| s.iter().map(|&x| size(x)).collect())),
            };
            // a size that is not a positive length under these parameters: the view chooses
            let sizes = sizes.and_then(|s| s.into_iter().collect::<Option<Vec<f64>>>());
            serde_json::json!({ "name": b.name, "at": b.at, "shape": shape, "size": sizes })
        })
        .collect();
    let points: Vec<serde_json::Value> = scene
        .points
        .iter()
        .map(|name| serde_json::json!({ "name": name }))
        .collect();
    let plots: Vec<serde_json::Value> = panels(scenario, trajectory)
        .iter()
        .map(|p| plot_json(p, &trajectory.t))
        .collect();
    let run = serde_json::json!({
        "title": scenario.title,
        "scenario": scenario.name,
        "model": model.id(),
        "scene": {
            "points": points,
            "links": links,
            "bodies": bodies,
            "trace": scene.trace,
        },
        "frames": { "t": rounded(&t, 6), "xyz": rounded(&xyz, 5) },
        "plots": plots,
    });
    let text = serde_json::to_string(&run).map_err(|e| e.to_string())?;
    Ok((text, frames.len()))
}

/// One plot panel over at most [`MAX_PLOTTED`] of its samples.
fn plot_json(panel: &Panel, t: &[f64]) -> serde_json::Value {
    let times = panel.times.as_deref().unwrap_or(t);
    let kept = thinned(times.len(), MAX_PLOTTED);
    let pick = |values: &[f64]| -> Vec<f64> { kept.iter().map(|&k| values[k]).collect() };
    let series: Vec<serde_json::Value> = panel
        .series
        .iter()
        .map(|(label, values)| {
            serde_json::json!({ "label": label, "values": significant(&pick(values), 6) })
        })
        .collect();
    serde_json::json!({
        "title": panel.title,
        "unit": panel.unit,
        "t": rounded(&pick(times), 6),
        "series": series,
    })
}

/// The samples drawn: at most [`FRAMES_PER_SECOND`] per simulated second and [`MAX_FRAMES`]
/// in all, evenly spread, the first and last always among them.
pub fn frame_indices(t: &[f64]) -> Vec<usize> {
    let span = match (t.first(), t.last()) {
        (Some(a), Some(b)) => b - a,
        _ => return Vec::new(),
    };
    let wanted = ((span * FRAMES_PER_SECOND).ceil() as usize + 1).min(MAX_FRAMES);
    thinned(t.len(), wanted)
}

/// `count` indices of `0..len` evenly spread, first and last included (all when `len` is
/// at most `count`).
fn thinned(len: usize, count: usize) -> Vec<usize> {
    if len <= count || count < 2 {
        return (0..len).collect();
    }
    let mut out: Vec<usize> = (0..count)
        .map(|i| ((i as f64) * ((len - 1) as f64) / ((count - 1) as f64)).round() as usize)
        .collect();
    out.dedup();
    out
}

/// Values rounded to `decimals` places: the page needs no more, and the file stays small.
fn rounded(values: &[f64], decimals: i32) -> Vec<f64> {
    let scale = 10f64.powi(decimals);
    values.iter().map(|v| (v * scale).round() / scale).collect()
}

/// Values rounded to `digits` significant digits (non-finite ones become null in JSON).
fn significant(values: &[f64], digits: i32) -> Vec<f64> {
    values
        .iter()
        .map(|&v| {
            if v == 0.0 || !v.is_finite() {
                return v;
            }
            // through a power of ten that is exact, so 123000 stays 123000
            let e = digits - 1 - v.abs().log10().floor() as i32;
            if e >= 0 {
                (v * 10f64.powi(e)).round() / 10f64.powi(e)
            } else {
                (v / 10f64.powi(-e)).round() * 10f64.powi(-e)
            }
        })
        .collect()
}

/// The paper's claims, as `crane simulate` checks them.
fn claims_table(claims: &[ClaimRow]) -> String {
    if claims.is_empty() {
        return String::new();
    }
    let mut out = String::from(
        "<h2>Claims</h2>\n<table>\n<tr><th>claim</th><th>where</th><th>paper</th><th>ours</th><th>holds</th></tr>\n",
    );
    for c in claims {
        let ours = c.ours.map_or_else(|| "—".to_owned(), |v| format!("{v:.4}"));
        let (class, holds) = if c.holds {
            ("holds", "yes")
        } else {
            ("fails", "no")
        };
        let _ = writeln!(
            out,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td class=\"{class}\">{holds} ({})</td></tr>",
            escape(&c.text),
            escape(&c.place),
            c.paper,
            ours,
            c.expected
        );
    }
    out.push_str("</table>\n");
    out
}

/// `text` safe inside HTML text and attribute values.
fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thinning_keeps_the_ends_and_spreads_evenly() {
        assert_eq!(thinned(5, 10), vec![0, 1, 2, 3, 4]);
        assert_eq!(thinned(11, 3), vec![0, 5, 10]);
        let kept = thinned(100_001, 2000);
        assert_eq!(kept.len(), 2000);
        assert_eq!((kept[0], kept[1999]), (0, 100_000));
        assert!(kept.windows(2).all(|w| w[1] > w[0] && w[1] - w[0] <= 51));
    }

    #[test]
    fn frames_follow_the_simulated_time() {
        let t: Vec<f64> = (0..=1000).map(|k| k as f64 * 0.01).collect(); // 10 s at 100 Hz
        assert_eq!(frame_indices(&t).len(), 301);
        let long: Vec<f64> = (0..=400_000).map(|k| k as f64 * 0.001).collect(); // 400 s
        assert_eq!(frame_indices(&long).len(), MAX_FRAMES);
        assert!(frame_indices(&[]).is_empty());
    }

    #[test]
    fn text_from_a_file_cannot_open_a_tag() {
        assert_eq!(
            escape("</script><b a=\"x\">'&"),
            "&lt;/script&gt;&lt;b a=&quot;x&quot;&gt;&#39;&amp;"
        );
        assert_eq!(
            significant(&[123456.7, -0.000123456789, 0.0], 3),
            vec![123000.0, -0.000123, 0.0]
        );
    }
}
