//! Per model: derivation time of the whole pipeline, size of the generated M + C + G, and
//! its evaluation time per call next to the sin/cos floor, all measured in this run.
//!
//! `cargo bench -p crane-tests --bench pipeline`

use build_tools::generate::model_files;
use build_tools::generate_model;
use crane_models::LagrangianModel;
use crane_tests::sampling::{coordinate_at, rate_at};
use nalgebra::SVector;
use std::hint::black_box;
use std::path::Path;
use std::time::{Duration, Instant};

/// Median of `runs` timings of `f`.
fn median(runs: usize, mut f: impl FnMut()) -> Duration {
    let mut times: Vec<Duration> = (0..runs)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed()
        })
        .collect();
    times.sort();
    times[runs / 2]
}

const STATES: usize = 256;
const ROUNDS: usize = 200;

struct Evaluation {
    id: &'static str,
    mcg_ns: f64,
    trig_floor_ns: f64,
}

fn states<M: LagrangianModel<N>, const N: usize>() -> Vec<(SVector<f64, N>, SVector<f64, N>)> {
    let mut x = 0x2545f4914f6cdd1du64;
    let mut next = move || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..STATES)
        .map(|_| {
            let q = SVector::from_fn(|i, _| coordinate_at(&M::COORDINATES[i], next()));
            let qd = SVector::from_fn(|_, _| rate_at(next()));
            (q, qd)
        })
        .collect()
}

fn evaluate<M: LagrangianModel<N>, const N: usize>() -> Evaluation {
    let p = M::default_params();
    let states = states::<M, N>();
    let per_call = |d: Duration| d.as_nanos() as f64 / STATES as f64;
    let mcg = median(ROUNDS, || {
        for (q, qd) in &states {
            let q = black_box(q);
            let qd = black_box(qd);
            black_box(M::mass_coriolis_gravity(&p, q, qd));
        }
    });
    let angles: Vec<usize> = (0..N)
        .filter(|&i| M::COORDINATES[i].unit == "rad")
        .collect();
    let floor = median(ROUNDS, || {
        for (q, _) in &states {
            let q = black_box(q);
            for &i in &angles {
                black_box(q[i].sin_cos());
            }
        }
    });
    Evaluation {
        id: M::ID,
        mcg_ns: per_call(mcg),
        trig_floor_ns: per_call(floor),
    }
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
    let mut evaluations = Vec::new();
    macro_rules! measure {
        ($module:ident, $model:ident, $n:literal) => {
            evaluations.push(evaluate::<crane_models::generated::$module::$model, $n>());
        };
    }
    crane_models::for_each_model!(measure);

    println!(
        "| model | derivation (ms) | M+C+G lines | M+C+G ops (add, mul, div, trig, root) | M+C+G eval (ns/call) | sin/cos floor (ns) | eval / floor |"
    );
    println!("|---|---:|---:|---|---:|---:|---:|");
    let mut total = Duration::ZERO;
    for file in model_files(&root.join("models")).unwrap() {
        let shown = format!("models/{}", file.file_name().unwrap().to_str().unwrap());
        let text = std::fs::read_to_string(&file).unwrap();
        let generated = generate_model(&shown, &text).expect("model generates");
        let derivation = median(5, || {
            black_box(generate_model(&shown, &text).unwrap());
        });
        total += derivation;
        let lines = mcg_lines(&generated.source);
        let o = generated.mcg_ops;
        let e = evaluations
            .iter()
            .find(|e| e.id == generated.model.id)
            .expect("model measured");
        println!(
            "| {} | {:.1} | {} | {} ({}, {}, {}, {}, {}) | {:.1} | {:.1} | {:.1} |",
            e.id,
            derivation.as_secs_f64() * 1e3,
            lines,
            o.total(),
            o.additions,
            o.multiplications,
            o.divisions,
            o.trig,
            o.roots,
            e.mcg_ns,
            e.trig_floor_ns,
            e.mcg_ns / e.trig_floor_ns.max(1e-9),
        );
    }
    println!(
        "\nall models: derivation {:.1} ms",
        total.as_secs_f64() * 1e3
    );
}

/// Lines of `mass_coriolis_gravity`.
fn mcg_lines(source: &str) -> usize {
    let mut count = 0;
    let mut inside = false;
    for line in source.lines() {
        if [
            "fn mass_matrix<",
            "fn coriolis_matrix<",
            "fn gravity_vector<",
        ]
        .iter()
        .any(|f| line.contains(f))
        {
            inside = true;
        } else if inside && line == "    }" {
            inside = false;
        }
        if inside {
            count += 1;
        }
    }
    count
}
