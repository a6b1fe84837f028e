//! The token form of an inline model, `model!(name { [model] ... })`.
//!
//! In: the tokens of the braces' body. Out: model text with every token at its own
//! line and column of the caller's file (so the text reads as the caller wrote it, with
//! `//` comments and everything before the braces blanked), and a map
//! from a position in that text back to the token there. A diagnostic's line and column
//! thus lead to the offending token's span, which a string literal cannot give on stable
//! Rust (`Literal::subspan` is nightly-only).

use proc_macro2::{Delimiter, Span, TokenStream, TokenTree};

/// A position in the laid-out text: 1-based line, 1-based column in characters.
type Position = (usize, usize);

/// One token of the body, where it sits in the text.
struct Placed {
    start: Position,
    end: Position,
    span: Span,
    string_literal: bool,
}

/// The body laid out as model text.
pub struct Layout {
    /// The model text.
    pub text: String,
    tokens: Vec<Placed>,
    fallback: Span,
}

/// Where a diagnostic at a text position points in the caller's source.
pub struct Located {
    /// The token at (or just before) the position.
    pub span: Span,
    /// The position lies inside a string literal rather than at its start, so the span
    /// alone does not show which part of the string is wrong.
    pub inside_string: bool,
}

/// Lays out `body`, the tokens between the braces that open at `open`.
pub fn lay_out(body: TokenStream, open: Span) -> Result<Layout, (Span, String)> {
    let mut layout = Layout {
        text: String::new(),
        tokens: Vec::new(),
        fallback: open,
    };
    if open.start().line == 0 {
        return Err((open, no_positions()));
    }
    // lines of the text are lines of the caller's file, so that a message naming a line
    // ("first at line 7") names the caller's
    let mut cursor: Position = (1, 1);
    walk(body, &mut cursor, &mut layout)?;
    layout.text.push('\n');
    Ok(layout)
}

fn no_positions() -> String {
    "the inline model's tokens carry no source positions (were they passed through another \
     macro?); give the model as a string: model!(name, r#\"...\"#)"
        .to_owned()
}

fn walk(
    stream: TokenStream,
    cursor: &mut Position,
    layout: &mut Layout,
) -> Result<(), (Span, String)> {
    let mut trees = stream.into_iter().peekable();
    while let Some(tree) = trees.next() {
        // `///` and `//!` comments reach a macro as `#[doc = "..."]` and `#![doc = "..."]`,
        // every token at the comment's start; they are comments of the model, not part of it
        if let TokenTree::Punct(punct) = &tree
            && punct.as_char() == '#'
        {
            let mut ahead = trees.clone();
            let inner = matches!(ahead.peek(), Some(TokenTree::Punct(p)) if p.as_char() == '!');
            if inner {
                ahead.next();
            }
            if let Some(TokenTree::Group(group)) = ahead.next()
                && is_doc_attribute(&group)
            {
                trees = ahead;
                continue;
            }
        }
        let (span, text, string_literal) = match tree {
            TokenTree::Group(group) => {
                let (open, close) = match group.delimiter() {
                    Delimiter::Brace => ("{", "}"),
                    Delimiter::Bracket => ("[", "]"),
                    Delimiter::Parenthesis => ("(", ")"),
                    Delimiter::None => return Err((group.span(), no_positions())),
                };
                place(group.span_open(), open, false, cursor, layout)?;
                walk(group.stream(), cursor, layout)?;
                (group.span_close(), close.to_owned(), false)
            }
            TokenTree::Literal(literal) => {
                let text = literal.to_string();
                let string_literal =
                    text.starts_with('"') || text.starts_with("r#") || text.starts_with("r\"");
                (literal.span(), text, string_literal)
            }
            TokenTree::Ident(ident) => (ident.span(), ident.to_string(), false),
            TokenTree::Punct(punct) => (punct.span(), punct.as_char().to_string(), false),
        };
        place(span, &text, string_literal, cursor, layout)?;
    }
    Ok(())
}

/// Whether `group` is the `[doc = "..."]` of a doc comment.
fn is_doc_attribute(group: &proc_macro2::Group) -> bool {
    group.delimiter() == Delimiter::Bracket
        && matches!(group.stream().into_iter().next(), Some(TokenTree::Ident(i)) if i == "doc")
}

/// Appends `text` at the source position of `span`, padding from `cursor`.
fn place(
    span: Span,
    text: &str,
    string_literal: bool,
    cursor: &mut Position,
    layout: &mut Layout,
) -> Result<(), (Span, String)> {
    let start = span.start();
    let at: Position = (start.line, start.column + 1);
    if start.line == 0 || at < *cursor {
        return Err((span, no_positions()));
    }
    while cursor.0 < at.0 {
        layout.text.push('\n');
        *cursor = (cursor.0 + 1, 1);
    }
    while cursor.1 < at.1 {
        layout.text.push(' ');
        cursor.1 += 1;
    }
    layout.text.push_str(text);
    for c in text.chars() {
        if c == '\n' {
            *cursor = (cursor.0 + 1, 1);
        } else {
            cursor.1 += 1;
        }
    }
    layout.tokens.push(Placed {
        start: at,
        end: *cursor,
        span,
        string_literal,
    });
    Ok(())
}

impl Layout {
    /// The token at `line`, `column` of the text, or the last one before it.
    pub fn locate(&self, line: usize, column: usize) -> Located {
        let at = (line, column);
        let token = self
            .tokens
            .iter()
            .rev()
            .find(|t| t.start <= at)
            .or_else(|| self.tokens.first());
        match token {
            Some(t) => Located {
                span: t.span,
                inside_string: t.string_literal && t.start < at && at < t.end,
            },
            None => Located {
                span: self.fallback,
                inside_string: false,
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{Layout, lay_out};
    use proc_macro2::TokenTree;
    use std::path::Path;

    /// `source` as the body of `name { ... }` in a macro call, laid out.
    fn laid_out(source: &str) -> Layout {
        let wrapped: proc_macro2::TokenStream = format!("{{{source}}}").parse().unwrap();
        let Some(TokenTree::Group(group)) = wrapped.into_iter().next() else {
            panic!("one group")
        };
        lay_out(group.stream(), group.span_open()).unwrap()
    }

    /// A model file without its comment lines, as a caller would write it in the macro.
    fn without_comments(text: &str) -> String {
        text.lines()
            .map(|l| {
                if l.trim_start().starts_with('#') {
                    ""
                } else {
                    l
                }
            })
            .collect::<Vec<_>>()
            .join("\n")
    }

    /// Every model file of the workspace, whatever is in `models/`.
    fn model_files() -> Vec<std::path::PathBuf> {
        let models = Path::new(env!("CARGO_MANIFEST_DIR")).join("../models");
        let mut files: Vec<_> = std::fs::read_dir(&models)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "toml"))
            .collect();
        files.sort();
        assert!(!files.is_empty(), "no model files in {}", models.display());
        files
    }

    #[test]
    fn every_model_laid_out_from_tokens_generates_the_same_code() {
        for file in model_files() {
            let text = std::fs::read_to_string(&file).unwrap();
            let plain = without_comments(&text);
            assert!(
                !plain.contains('#'),
                "{}: a comment after a value",
                file.display()
            );
            let layout = laid_out(&plain);
            let name = format!("{}.toml", file.file_stem().unwrap().to_str().unwrap());
            let from_tokens = build_tools::generate::model_module(&name, &layout.text)
                .unwrap()
                .to_string();
            let from_file = build_tools::generate::model_module(&name, &text)
                .unwrap()
                .to_string();
            assert_eq!(from_tokens, from_file, "{}", file.display());
        }
    }

    #[test]
    fn doc_comments_in_the_token_form_are_comments() {
        let source =
            "//! a crane\n[model]\n/// the type\nname = \"X\"\n\n[energy]\nT = \"m*dot(x)^2\"\n";
        let layout = laid_out(source);
        let expected = "\n[model]\n\nname = \"X\"\n\n[energy]\nT = \"m*dot(x)^2\"";
        assert_eq!(layout.text.trim_end(), expected);
        // a `#` that is not a doc attribute is still laid out, for the parser to refuse
        assert!(laid_out("a = 1\n# b").text.contains('#'));
    }

    #[test]
    fn a_position_maps_back_to_its_token() {
        let source = "[model]\nname = \"X\"\n\n[energy]\nT = \"m*dot(x)^2\"\n";
        let layout = laid_out(source);
        assert_eq!(layout.text.trim(), source.trim());
        // `name` on line 2
        let name = layout.locate(2, 1);
        assert_eq!(name.span.start().line, 2);
        assert_eq!(name.span.start().column, 0);
        assert!(!name.inside_string);
        // the `x` inside the string on line 5
        let x = layout.locate(5, 12);
        assert_eq!(x.span.start().line, 5);
        assert_eq!(x.span.start().column, 4);
        assert!(x.inside_string);
    }

    /// Characters that mean something in model files and in Rust tokens.
    const ALPHABET: &[char] = &[
        '(', ')', '[', ']', '{', '}', '*', '^', '-', ',', '=', '"', '\'', '.', ' ', '\n', '#', '/',
        'x', 'd', '0', '1', 'e', 'r',
    ];

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig {
            cases: 600, failure_persistence: None, ..Default::default()
        })]

        /// Mutated models that still lex as Rust tokens: laying them out, running the
        /// pipeline and mapping its diagnostic back to a token never panics.
        #[test]
        fn mutated_token_models_never_panic(
            model in proptest::prelude::any::<usize>(),
            edits in proptest::collection::vec(
                (proptest::prelude::any::<usize>(), 0usize..6, proptest::sample::select(ALPHABET)),
                1..6,
            )
        ) {
            let files = model_files();
            let text = std::fs::read_to_string(&files[model % files.len()]).unwrap();
            let mut chars: Vec<char> = without_comments(&text).chars().collect();
            for (at, delete, insert) in edits {
                let at = at % (chars.len() + 1);
                let end = (at + delete).min(chars.len());
                chars.splice(at..end, [insert]);
            }
            let mutated: String = chars.into_iter().collect();
            let Ok(wrapped) = format!("{{{mutated}}}").parse::<proc_macro2::TokenStream>() else {
                return Ok(());
            };
            let Some(TokenTree::Group(group)) = wrapped.into_iter().next() else {
                return Ok(());
            };
            if let Ok(layout) = lay_out(group.stream(), group.span_open())
                && let Err(d) = build_tools::generate::model_module("fuzzed.toml", &layout.text)
            {
                let _ = layout.locate(d.line, d.column);
            }
        }
    }

    /// A flat sum or product of thousands of terms, inline in the macro, runs on a stack
    /// far smaller than the compiler's: no stage recurses along a chain.
    #[test]
    fn long_chains_in_the_token_form_need_little_stack() {
        let sum = vec!["x"; 5000].join(" + ");
        let product = vec!["(1 + x/1000)"; 2000].join("*");
        let source = format!(
            "[model]\nname = \"Chain\"\ntitle = \"t\"\nsource = \"s\"\n[coordinates]\n\
             x = {{ unit = \"m\", doc = \"x\" }}\n[energy]\nT = \"dot(x)^2/2\"\n\
             V = \"{sum} - {product}\"\n"
        );
        let layout = laid_out(&source);
        let result = std::thread::Builder::new()
            .stack_size(1 << 20)
            .spawn(move || {
                build_tools::generate::model_module("chain.toml", &layout.text).map(|_| ())
            })
            .unwrap()
            .join()
            .expect("no stack overflow");
        // the product has degree 2000, past what one power expands: refused, not crashed
        let message = result.unwrap_err().message;
        assert!(
            message.contains("exponent") || message.contains("work"),
            "{message}"
        );
    }
}
