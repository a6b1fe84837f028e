//! `crane_derive::model!`: a crane model file turned into Rust at compile time.
//!
//! ```ignore
//! crane_derive::model!("models/my_crane.toml");          // a file, relative to CARGO_MANIFEST_DIR
//! crane_derive::model!(my_crane {                        // the model inline, as tokens
//!     [model]
//!     name = "MyCrane"
//!     // ...
//! });
//! crane_derive::model!(my_crane, r#"[model] ... "#);     // the model text inline, as a string
//! ```
//!
//! The token form reads as the model file does, with `//` comments instead of `#`, and its
//! errors point at the offending token; the string form takes a model file's text verbatim,
//! and its errors point at the string, naming line and column inside it.
//!
//! Either expands to `pub mod <id> { ... }` holding exactly the code
//! `cargo run -p build-tools -- generate` writes for that model, implementing
//! `crane_models::LagrangianModel`. The calling crate depends on `crane-models` and
//! `nalgebra`. This crate only parses the input and reports errors; the pipeline is the
//! `build-tools` library.

mod tokens;

use proc_macro::TokenStream;
use proc_macro2::{Delimiter, Group, Span, TokenTree};
use quote::{quote, quote_spanned};
use std::path::{Component, Path, PathBuf};
use syn::parse::{Parse, ParseStream};
use syn::{Ident, LitStr, Token};

enum Input {
    File(LitStr),
    Inline(Ident, LitStr),
    Tokens(Ident, Group),
}

impl Parse for Input {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        if input.peek(LitStr) {
            let path: LitStr = input.parse()?;
            if !input.is_empty() {
                return Err(input.error(
                    "expected only the model file's path, e.g. model!(\"models/my_crane.toml\")",
                ));
            }
            return Ok(Input::File(path));
        }
        let id: Ident = input.parse().map_err(|e| {
            syn::Error::new(
                e.span(),
                "expected a model file path (\"models/x.toml\") or an inline model `name { ... }` or `name, r#\"...\"#`",
            )
        })?;
        if input.peek(syn::token::Brace) {
            let Ok(TokenTree::Group(body)) = input.parse::<TokenTree>() else {
                return Err(input.error("expected the model in braces"));
            };
            if !input.is_empty() {
                return Err(input.error("expected nothing after the model's closing brace"));
            }
            debug_assert_eq!(body.delimiter(), Delimiter::Brace);
            return Ok(Input::Tokens(id, body));
        }
        input.parse::<Token![,]>()?;
        let text: LitStr = input.parse()?;
        if !input.is_empty() {
            return Err(input.error("expected nothing after the model text"));
        }
        Ok(Input::Inline(id, text))
    }
}

/// Expands a crane model file (or inline model text) into its generated module.
#[proc_macro]
pub fn model(input: TokenStream) -> TokenStream {
    let input = syn::parse_macro_input!(input as Input);
    match expand(input) {
        Ok(tokens) => tokens.into(),
        Err((span, message)) => quote_spanned!(span=> ::core::compile_error!(#message);).into(),
    }
}

fn expand(input: Input) -> Result<proc_macro2::TokenStream, (Span, String)> {
    match input {
        Input::File(path) => {
            let span = path.span();
            let root = std::env::var_os("CARGO_MANIFEST_DIR")
                .map(PathBuf::from)
                .ok_or((span, "CARGO_MANIFEST_DIR is not set".to_owned()))?;
            let (file, text) = load(&root, &path.value()).map_err(|m| (span, m))?;
            let module = build_tools::generate::model_module(&path.value(), &text)
                .map_err(|d| (span, d.to_string()))?;
            let tracked = file.to_string_lossy().into_owned();
            // include_bytes! makes cargo rebuild the caller when the model file changes
            Ok(quote! {
                #module
                const _: &[u8] = include_bytes!(#tracked);
            })
        }
        Input::Inline(id, text) => {
            let shown = format!("{id}.toml");
            build_tools::generate::model_module(&shown, &text.value())
                .map_err(|d| (text.span(), format!("inline model `{id}`: {d}")))
        }
        Input::Tokens(id, body) => {
            let layout = tokens::lay_out(body.stream(), body.span_open())?;
            let shown = format!("{id}.toml");
            build_tools::generate::model_module(&shown, &layout.text).map_err(|d| {
                let at = layout.locate(d.line, d.column);
                let message = if at.inside_string {
                    // the span is the whole string: show which part of it is meant
                    let indent = d.source_line.len() - d.source_line.trim_start().len();
                    let underline = d.underline();
                    format!(
                        "{}\n  {}\n  {}",
                        d.message,
                        &d.source_line[indent..],
                        underline.get(indent..).unwrap_or(&underline)
                    )
                } else {
                    d.message
                };
                (at.span, message)
            })
        }
    }
}

/// The model file `relative` to the crate directory `root`: its absolute path and text.
/// Paths that leave `root` (by `..` or a link), missing files and non-UTF-8 text are errors.
fn load(root: &Path, relative: &str) -> Result<(PathBuf, String), String> {
    let candidate = Path::new(relative);
    if candidate.is_absolute() {
        return Err(format!(
            "`{relative}` is absolute; give the model file relative to the crate directory"
        ));
    }
    let mut depth = 0i32;
    for part in candidate.components() {
        match part {
            Component::ParentDir => depth -= 1,
            Component::Normal(_) => depth += 1,
            _ => {}
        }
        if depth < 0 {
            return Err(format!(
                "`{relative}` leaves the crate directory; model files must be inside it"
            ));
        }
    }
    let root = root
        .canonicalize()
        .map_err(|e| format!("cannot resolve the crate directory: {e}"))?;
    let file = root.join(candidate).canonicalize().map_err(|e| {
        format!(
            "cannot find the model file `{relative}` (relative to {}): {e}",
            root.display()
        )
    })?;
    if !file.starts_with(&root) {
        return Err(format!(
            "`{relative}` leaves the crate directory (through a link); model files must be inside it"
        ));
    }
    // reading a FIFO or a device would block the compiler or read without end
    let metadata =
        std::fs::metadata(&file).map_err(|e| format!("cannot read `{relative}`: {e}"))?;
    if !metadata.is_file() {
        return Err(format!(
            "`{relative}` is not a regular file; a model file must be a plain file"
        ));
    }
    let bytes = std::fs::read(&file).map_err(|e| format!("cannot read `{relative}`: {e}"))?;
    let text = String::from_utf8(bytes).map_err(|_| format!("`{relative}` is not UTF-8 text"))?;
    Ok((file, text))
}

#[cfg(test)]
mod tests {
    use super::load;
    use std::path::Path;

    fn root() -> &'static Path {
        Path::new(env!("CARGO_MANIFEST_DIR"))
    }

    #[test]
    fn reads_a_model_inside_the_crate() {
        let (file, text) = load(root(), "tests/models/cart_pendulum.toml").unwrap();
        assert!(file.is_absolute());
        assert!(text.contains("CartPendulum"));
    }

    #[test]
    fn refuses_what_it_should() {
        let err = |p: &str| load(root(), p).unwrap_err();
        assert!(err("tests/models/not_utf8.toml").contains("not UTF-8"));
        assert!(err("tests/models/missing.toml").contains("cannot find the model file"));
        assert!(err("../models/overhead_crane_3d.toml").contains("leaves the crate directory"));
        assert!(err("tests/../../models/x.toml").contains("leaves the crate directory"));
        assert!(err("/etc/passwd").contains("absolute"));
        assert!(err("tests").contains("not a regular file"));
    }

    #[test]
    fn refuses_a_fifo_instead_of_blocking() {
        let dir = std::env::temp_dir().join(format!("crane-derive-fifo-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let fifo = dir.join("pipe.toml");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        if !made.is_ok_and(|s| s.success()) {
            eprintln!("no mkfifo on this machine; skipped");
            return;
        }
        let result = load(&dir, "pipe.toml");
        std::fs::remove_dir_all(&dir).unwrap();
        assert!(result.unwrap_err().contains("not a regular file"));
    }
}
