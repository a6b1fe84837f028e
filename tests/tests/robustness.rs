//! The parser and the whole pipeline never panic and never hang, on arbitrary text and on
//! mutated model files. Each input must finish within a generous bound, so a hang fails
//! the test instead of stalling CI.

use build_tools::generate_model;
use proptest::prelude::*;
use std::time::{Duration, Instant};

const MODELS: &[(&str, &str)] = &[
    (
        "overhead_crane_3d",
        include_str!("../../models/overhead_crane_3d.toml"),
    ),
    (
        "knuckle_boom_crane",
        include_str!("../../models/knuckle_boom_crane.toml"),
    ),
    (
        "bifilar_crane_payload",
        include_str!("../../models/bifilar_crane_payload.toml"),
    ),
    (
        "spherical_pendulum",
        include_str!("../../models/spherical_pendulum.toml"),
    ),
    (
        "double_pendulum_crane",
        include_str!("../../models/double_pendulum_crane.toml"),
    ),
];

/// Characters that mean something in model files, so mutations reach deep into the pipeline.
const ALPHABET: &[char] = &[
    '(', ')', '[', ']', '*', '^', '+', '-', '/', ',', '=', '"', '\'', '.', ' ', '\n', '#', '{',
    '}', '<', '>', 'x', 'q', 'd', 't', 's', 'i', 'n', 'o', '0', '1', '2', '9', 'e', 'π', '\u{0}',
];

fn run(text: &str) -> Duration {
    let start = Instant::now();
    // the result may be an error: what matters is that it returns
    let _ = generate_model("models/fuzzed.toml", text);
    start.elapsed()
}

#[derive(Clone, Debug)]
enum Mutation {
    Delete(usize, usize),
    Insert(usize, char),
    DuplicateLine(usize),
    Swap(usize, usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), 1usize..12).prop_map(|(a, n)| Mutation::Delete(a, n)),
        (any::<usize>(), proptest::sample::select(ALPHABET))
            .prop_map(|(a, c)| Mutation::Insert(a, c)),
        any::<usize>().prop_map(Mutation::DuplicateLine),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::Swap(a, b)),
    ]
}

fn apply(text: &str, mutations: &[Mutation]) -> String {
    let mut chars: Vec<char> = text.chars().collect();
    for m in mutations {
        let n = chars.len().max(1);
        match *m {
            Mutation::Delete(at, len) => {
                let at = at % n;
                let end = (at + len).min(chars.len());
                chars.drain(at.min(end)..end);
            }
            Mutation::Insert(at, c) => chars.insert(at % (chars.len() + 1), c),
            Mutation::DuplicateLine(at) => {
                let s: String = chars.iter().collect();
                let lines: Vec<&str> = s.lines().collect();
                if !lines.is_empty() {
                    let k = at % lines.len();
                    let mut out: Vec<&str> = lines.clone();
                    out.insert(k, lines[k]);
                    chars = out.join("\n").chars().collect();
                }
            }
            Mutation::Swap(a, b) => {
                if !chars.is_empty() {
                    let (a, b) = (a % chars.len(), b % chars.len());
                    chars.swap(a, b);
                }
            }
        }
    }
    chars.into_iter().collect()
}

const LIMIT: Duration = Duration::from_secs(20);

proptest! {
    #![proptest_config(ProptestConfig { cases: 600, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_text_never_panics(text in "\\PC{0,400}") {
        prop_assert!(run(&text) < LIMIT);
    }

    #[test]
    fn mutated_model_files_never_panic(
        model in proptest::sample::select(MODELS),
        mutations in proptest::collection::vec(mutation(), 1..6),
    ) {
        let text = apply(model.1, &mutations);
        prop_assert!(run(&text) < LIMIT, "{} after {:?}", model.0, mutations);
    }
}
