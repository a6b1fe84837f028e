//! The view of a run as an animated GIF, for places a page cannot go (a paper, a README): in,
//! a scenario and its trajectory; out, a GIF file of the same scene as the page, seen from the
//! side (x, z) and from above (x, y), drawn with plotters' bitmap backend.

use crate::scenario::Scenario;
use crate::simulate::Trajectory;
use crane_models::runtime::visual::{LinkKind, Shape};
use plotters::prelude::*;
use std::path::Path;

/// Frames of an animation, at most; at [`FRAME_DELAY_MS`] a 20 s loop.
pub const MAX_GIF_FRAMES: usize = 200;
/// Samples of the trace, at most: finer than the frames, so a fast swing stays a curve.
const MAX_TRACED: usize = 4000;
/// Time each frame is shown, ms.
pub const FRAME_DELAY_MS: u32 = 100;
/// Pixels of each of the two views (square).
const VIEW_SIZE: u32 = 360;

/// Writes the animation of `trajectory` to `path`; the number of frames written.
pub fn write_gif(
    scenario: &Scenario,
    trajectory: &Trajectory,
    path: &Path,
) -> Result<usize, String> {
    let model = scenario.model;
    let params = &scenario.setup.params;
    let scene = model.visual_scene();
    let frames = frame_samples(trajectory.t.len());
    let mut points: Vec<Vec<[f64; 3]>> = Vec::with_capacity(frames.len());
    for &k in &frames {
        let p = model
            .visual_positions(params, &trajectory.q[k])
            .map_err(|e| format!("the view's points at t = {} s: {e}", trajectory.t[k]))?;
        if p.iter().any(|x| !x.is_finite()) {
            return Err(format!(
                "the view's points at t = {} s are not finite; the animation would draw nothing there",
                trajectory.t[k]
            ));
        }
        points.push(p.column_iter().map(|c| [c[0], c[1], c[2]]).collect());
    }
    // the trace point at finer samples, and the frame each frame's trace runs to
    let traced = super::thinned(trajectory.t.len(), MAX_TRACED);
    let mut trace: Vec<[f64; 3]> = Vec::new();
    if let Some(point) = scene.trace {
        for &k in &traced {
            let p = model
                .visual_positions(params, &trajectory.q[k])
                .map_err(|e| format!("the view's points at t = {} s: {e}", trajectory.t[k]))?;
            let c = p.column(point);
            trace.push([c[0], c[1], c[2]]);
        }
    }
    let traced_until: Vec<usize> = frames
        .iter()
        .map(|&k| traced.partition_point(|&j| j <= k))
        .collect();
    let everything = || points.iter().flatten().chain(&trace);
    let side = Bounds::of(everything(), 0, 2);
    let top = Bounds::of(everything(), 0, 1);
    let fail = |e: DrawingAreaErrorKind<_>| format!("{}: {e}", path.display());
    let root = BitMapBackend::gif(path, (2 * VIEW_SIZE, VIEW_SIZE), FRAME_DELAY_MS)
        .map_err(|e| format!("{}: {e:?}", path.display()))?
        .into_drawing_area();
    for (f, frame) in points.iter().enumerate() {
        root.fill(&WHITE).map_err(fail)?;
        let (left, right) = root.split_horizontally(VIEW_SIZE);
        for (area, bounds, (a, b)) in [(&left, &side, (0, 2)), (&right, &top, (0, 1))] {
            let px = |p: &[f64; 3]| bounds.pixel(p[a], p[b]);
            area.draw(&Rectangle::new(
                [(0, 0), (VIEW_SIZE as i32 - 1, VIEW_SIZE as i32 - 1)],
                BLACK.mix(0.3),
            ))
            .map_err(fail)?;
            if !trace.is_empty() {
                let path: Vec<(i32, i32)> = trace[..traced_until[f]].iter().map(px).collect();
                area.draw(&PathElement::new(path, RGBColor(192, 48, 48).mix(0.8)))
                    .map_err(fail)?;
            }
            for link in scene.links {
                let (style, width) = match link.kind {
                    LinkKind::Beam => (RGBColor(224, 160, 0), 5),
                    LinkKind::Rope => (RGBColor(48, 48, 48), 1),
                    LinkKind::Cable => (RGBColor(80, 80, 80), 1),
                };
                let ends = vec![px(&frame[link.from]), px(&frame[link.to])];
                area.draw(&PathElement::new(ends, style.stroke_width(width)))
                    .map_err(fail)?;
            }
            for body in scene.bodies {
                let (x, y) = px(&frame[body.at]);
                let blue = RGBColor(48, 96, 192).filled();
                match body.shape {
                    Shape::Box(_) => {
                        area.draw(&Rectangle::new([(x - 6, y - 5), (x + 6, y + 5)], blue))
                    }
                    Shape::Sphere(_) | Shape::Cylinder(_) => {
                        area.draw(&Circle::new((x, y), 5, blue))
                    }
                }
                .map_err(fail)?;
            }
        }
        root.present().map_err(fail)?;
    }
    Ok(points.len())
}

/// The samples an animation shows: at most [`MAX_GIF_FRAMES`], evenly spread over the run.
pub fn frame_samples(len: usize) -> Vec<usize> {
    super::thinned(len, MAX_GIF_FRAMES)
}

/// The part of a plane (two axes of the model's frame) a view shows, with equal scales.
struct Bounds {
    centre: (f64, f64),
    /// Model units per pixel.
    scale: f64,
}

impl Bounds {
    /// Everything axes `a` and `b` of `points` reach, with a margin.
    fn of<'p>(points: impl Iterator<Item = &'p [f64; 3]>, a: usize, b: usize) -> Bounds {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in points {
            for (i, axis) in [a, b].into_iter().enumerate() {
                lo[i] = lo[i].min(p[axis]);
                hi[i] = hi[i].max(p[axis]);
            }
        }
        let extent = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1e-3);
        Bounds {
            centre: ((lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0),
            scale: 1.15 * extent / f64::from(VIEW_SIZE),
        }
    }

    /// The pixel of (u, v): u to the right, v up.
    fn pixel(&self, u: f64, v: f64) -> (i32, i32) {
        let half = f64::from(VIEW_SIZE) / 2.0;
        (
            (half + (u - self.centre.0) / self.scale).round() as i32,
            (half - (v - self.centre.1) / self.scale).round() as i32,
        )
    }
}
