//! The inputs made from the model files on disk: the files themselves and their mutations.

use super::*;

// ---------------------------------------------------------------- model files on disk

/// Every `models/*.toml`, read when the tests run, as (file name, text).
pub(crate) static MODEL_FILES: LazyLock<Vec<(String, String)>> = LazyLock::new(|| {
    let dir = workspace_root().join("models");
    let mut files: Vec<(String, String)> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|entry| entry.expect("a directory entry").path())
        .filter(|path| path.extension().is_some_and(|e| e == "toml"))
        .map(|path| {
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            let text = std::fs::read_to_string(&path)
                .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            (name, text)
        })
        .collect();
    files.sort();
    assert!(!files.is_empty(), "no model files in {}", dir.display());
    files
});

#[test]
pub(crate) fn every_model_file_generates_clean_rust() {
    for (name, text) in MODEL_FILES.iter() {
        let generated = generate_model(&format!("models/{name}"), text)
            .unwrap_or_else(|d| panic!("{name}: {d}"));
        if let Err(e) = clean_rust(&generated.source) {
            panic!("{name}: {e}");
        }
    }
}

// ---------------------------------------------------------------- mutations of text

/// Characters that mean something in model files, so mutations reach deep into the pipeline.
pub(crate) const ALPHABET: &[char] = &[
    '(', ')', '[', ']', '*', '^', '+', '-', '/', ',', '=', '"', '\'', '.', ' ', '\n', '#', '{',
    '}', '<', '>', 'x', 'q', 'd', 't', 's', 'i', 'n', 'o', '0', '1', '2', '9', 'e', 'π', '\u{0}',
    '\r', '\\', '\u{202E}', '\u{2066}',
];

/// Pieces of the language that reach its checks: velocities through `dt`, inputs in odd
/// places, roots, norms and exponentials at the edge of their domain.
pub(crate) const TOKENS: &[&str] = &[
    "dt(",
    "dt(x)",
    "dt(p)[2]",
    "dot(x)",
    "*dt(x)^2",
    "norm(",
    "norm(dt(p))",
    "sqrt(-1)*",
    "sqrt(norm2(dt(p)))*",
    "exp(710)*",
    "exp(",
    "abs(",
    "tanh(",
    "1e308*",
    "+ F",
    "*F",
];

#[derive(Clone, Debug)]
pub(crate) enum Mutation {
    Delete(usize, usize),
    Insert(usize, char),
    InsertToken(usize, &'static str),
    DuplicateLine(usize),
    Swap(usize, usize),
}

pub(crate) fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), 1usize..12).prop_map(|(a, n)| Mutation::Delete(a, n)),
        (any::<usize>(), proptest::sample::select(ALPHABET))
            .prop_map(|(a, c)| Mutation::Insert(a, c)),
        (any::<usize>(), proptest::sample::select(TOKENS))
            .prop_map(|(a, t)| Mutation::InsertToken(a, t)),
        any::<usize>().prop_map(Mutation::DuplicateLine),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::Swap(a, b)),
    ]
}

pub(crate) fn apply(text: &str, mutations: &[Mutation]) -> String {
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
            Mutation::InsertToken(at, token) => {
                // after a quote, so that most tokens land at the start of an expression
                let quotes: Vec<usize> = (0..chars.len()).filter(|&i| chars[i] == '"').collect();
                let at = match quotes.len() {
                    0 => at % (chars.len() + 1),
                    k => quotes[at % k] + 1,
                };
                chars.splice(at..at, token.chars());
            }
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

pub(crate) fn model_file() -> impl Strategy<Value = (String, String)> {
    proptest::sample::select(MODEL_FILES.clone())
}
