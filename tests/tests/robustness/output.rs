//! What the generated source must be when the pipeline accepts an input: clean Rust, finite literals, functions that read only their arguments.

// ---------------------------------------------------------------- what Ok output must be

/// Bidirectional-text controls: they make source read differently from how it
/// compiles, and rustc rejects them in comments and literals.
pub(crate) const BIDI: &[char] = &[
    '\u{061C}', '\u{200E}', '\u{200F}', '\u{202A}', '\u{202B}', '\u{202C}', '\u{202D}', '\u{202E}',
    '\u{2066}', '\u{2067}', '\u{2068}', '\u{2069}',
];

/// The generated source is a Rust file, free of control characters other than `\n`
/// and of bidi controls, with only finite float literals.
pub(crate) fn clean_rust(source: &str) -> Result<syn::File, String> {
    for (line, text) in source.split('\n').enumerate() {
        if let Some(c) = text.chars().find(|c| c.is_control() || BIDI.contains(c)) {
            return Err(format!(
                "the source has {c:?} on line {}: {text:?}",
                line + 1
            ));
        }
    }
    let file =
        syn::parse_file(source).map_err(|e| format!("the source is not a Rust file: {e}"))?;
    let tokens = quote::ToTokens::into_token_stream(file.clone());
    let buffer = syn::buffer::TokenBuffer::new2(tokens);
    finite_literals(buffer.begin())?;
    reads_only_its_arguments(&file)?;
    Ok(file)
}

/// The state arguments a generated function may take: a function that reads one it does not
/// take (a `potential_energy` reading `qd`) does not compile.
pub(crate) const STATE_ARGUMENTS: &[&str] = &["q", "qd", "qdd", "u", "tau"];

/// Every function of the file names only the state arguments it takes.
pub(crate) fn reads_only_its_arguments(file: &syn::File) -> Result<(), String> {
    fn functions(
        items: &[syn::Item],
        out: &mut Vec<(String, Vec<String>, proc_macro2::TokenStream)>,
    ) {
        for item in items {
            match item {
                syn::Item::Impl(i) => {
                    for member in &i.items {
                        if let syn::ImplItem::Fn(f) = member {
                            out.push(signature(
                                &f.sig,
                                quote::ToTokens::to_token_stream(&f.block),
                            ));
                        }
                    }
                }
                syn::Item::Fn(f) => out.push(signature(
                    &f.sig,
                    quote::ToTokens::to_token_stream(&f.block),
                )),
                syn::Item::Mod(m) => {
                    if let Some((_, items)) = &m.content {
                        functions(items, out);
                    }
                }
                _ => {}
            }
        }
    }
    fn signature(
        sig: &syn::Signature,
        body: proc_macro2::TokenStream,
    ) -> (String, Vec<String>, proc_macro2::TokenStream) {
        let arguments = sig
            .inputs
            .iter()
            .filter_map(|a| match a {
                syn::FnArg::Typed(t) => match &*t.pat {
                    syn::Pat::Ident(i) => Some(i.ident.to_string()),
                    _ => None,
                },
                syn::FnArg::Receiver(_) => None,
            })
            .collect();
        (sig.ident.to_string(), arguments, body)
    }
    fn names(tokens: proc_macro2::TokenStream, out: &mut Vec<String>) {
        for tree in tokens {
            match tree {
                proc_macro2::TokenTree::Ident(i) => out.push(i.to_string()),
                proc_macro2::TokenTree::Group(g) => names(g.stream(), out),
                _ => {}
            }
        }
    }
    let mut all = Vec::new();
    functions(&file.items, &mut all);
    for (name, arguments, body) in all {
        let mut used = Vec::new();
        names(body.clone(), &mut used);
        // a local of the same name (`let q = ...`) is the function's own
        let text = body.to_string();
        let bound: Vec<String> = text
            .split("let ")
            .skip(1)
            .flat_map(|rest| {
                // `let x`, `let mut x` or `let (x, mut y)`
                let pattern = match rest.strip_prefix('(') {
                    Some(tuple) => tuple.split(')').next().unwrap_or(""),
                    None => rest.split([':', '=']).next().unwrap_or(""),
                };
                pattern
                    .split(',')
                    .filter_map(|name| name.split_whitespace().last().map(str::to_owned))
                    .collect::<Vec<_>>()
            })
            .collect();
        for state in STATE_ARGUMENTS {
            if used.iter().any(|u| u == state)
                && !arguments.iter().any(|a| a == state)
                && !bound.iter().any(|b| b == state)
            {
                return Err(format!("`{name}` reads `{state}`, which it does not take"));
            }
        }
    }
    Ok(())
}

/// Every float literal is finite, and no name stands for an infinity or a NaN.
pub(crate) fn finite_literals(mut cursor: syn::buffer::Cursor<'_>) -> Result<(), String> {
    while !cursor.eof() {
        if let Some((inside, _, _, next)) = cursor.any_group() {
            finite_literals(inside)?;
            cursor = next;
        } else if let Some((literal, next)) = cursor.literal() {
            let text = literal.to_string();
            if let Ok(syn::Lit::Float(f)) = syn::parse_str::<syn::Lit>(&text) {
                match f.base10_parse::<f64>() {
                    Ok(v) if v.is_finite() => {}
                    _ => return Err(format!("the float literal {text} is not finite")),
                }
            }
            cursor = next;
        } else if let Some((ident, next)) = cursor.ident() {
            let name = ident.to_string();
            if ["inf", "NaN", "nan", "INFINITY", "NEG_INFINITY", "NAN"].contains(&name.as_str()) {
                return Err(format!("the source has `{name}`, not a finite number"));
            }
            cursor = next;
        } else if let Some((_, next)) = cursor.token_tree() {
            cursor = next;
        } else {
            break;
        }
    }
    Ok(())
}
