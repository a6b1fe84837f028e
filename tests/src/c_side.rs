//! The models' C export, compiled by gcc and loaded: what the C export test and the C
//! benchmark share. Every model file in `models/` is exported with `build-tools`'
//! `generate_c`, compiled as a shared library with the strictest warnings, and its
//! functions are called through pointers, as the header declares them.

use crate::workspace_root;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The warnings every build of the C is held to.
pub const WARNINGS: &[&str] = &["-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror"];

/// Every model file's C, written into `out/<id>/` with a shim that reports the size of the
/// parameters' struct (which only the compiler knows): (id, directory).
pub fn export_all(out: &Path) -> Vec<(String, PathBuf)> {
    let root = workspace_root();
    let _ = std::fs::remove_dir_all(out);
    let mut models = Vec::new();
    for path in build_tools::generate::model_files(&root.join("models")).expect("models/") {
        let shown = format!(
            "models/{}",
            path.file_name().unwrap_or_default().to_string_lossy()
        );
        let text = std::fs::read_to_string(&path).expect("model file");
        let files = build_tools::generate::generate_c(&shown, &text)
            .unwrap_or_else(|d| panic!("{shown} does not export: {d}"));
        let id = files[0].0.trim_end_matches(".h").to_owned();
        let dir = out.join(&id);
        std::fs::create_dir_all(&dir).expect("output directory");
        for (name, text) in &files {
            std::fs::write(dir.join(name), text).expect("write C");
        }
        std::fs::write(
            dir.join("shim.c"),
            format!(
                "#include \"{id}.h\"\n#include <stddef.h>\n\
                 size_t harness_params_size(void);\n\
                 size_t harness_params_size(void) {{ return sizeof(crane_{id}_params); }}\n"
            ),
        )
        .expect("write shim");
        models.push((id, dir));
    }
    assert!(!models.is_empty(), "no model files in models/");
    models
}

/// What a C function returns.
pub enum Returns {
    /// `void`.
    Nothing,
    /// `double`.
    Double(f64),
    /// `int`, a return code.
    Code(i32),
}

/// One model's C, compiled with some flags and loaded.
pub struct Library {
    library: libloading::Library,
    /// The model's id: its functions are `crane_<id>_<function>`.
    pub id: String,
}

macro_rules! call_with {
    ($library:expr, $name:expr, $returns:ty, $pointers:expr, $($i:literal)*) => {{
        type F = unsafe extern "C" fn($(call_with!(@pointer $i)),*) -> $returns;
        // SAFETY: every exported function takes only pointers (and returns void, double or
        // int, as the caller says); the pointers are to buffers of the sizes the header
        // declares.
        unsafe {
            let f: libloading::Symbol<F> = $library.get($name.as_bytes()).expect("symbol");
            f($($pointers[$i]),*)
        }
    }};
    (@pointer $i:literal) => { *mut f64 };
}

impl Library {
    /// Compiles the C in `dir` with [`WARNINGS`] and `flags` into `lib<name>.so` and loads
    /// it; panics with gcc's words.
    pub fn compile(id: &str, dir: &Path, name: &str, flags: &[&str]) -> Self {
        let path = dir.join(format!("lib{name}.so"));
        let output = Command::new("gcc")
            .args(WARNINGS)
            .args(flags)
            .args(["-fPIC", "-shared", "-o"])
            .arg(&path)
            .arg(dir.join(format!("{id}.c")))
            .arg(dir.join("shim.c"))
            .arg("-lm")
            .output()
            .expect("gcc runs");
        assert!(
            output.status.success(),
            "gcc {flags:?} refuses {id}.c:\n{}",
            String::from_utf8_lossy(&output.stderr)
        );
        // SAFETY: the library was just compiled from the exported C, which runs no
        // initialisers.
        let library = unsafe { libloading::Library::new(&path) }.expect("load library");
        Library {
            library,
            id: id.to_owned(),
        }
    }

    /// The parameters' struct from `values` by `crane_<id>_params_new`, as doubles.
    pub fn params(&self, values: &[f64]) -> Vec<f64> {
        // SAFETY: the shim's function takes nothing and returns a size.
        let size = unsafe {
            let f: libloading::Symbol<unsafe extern "C" fn() -> usize> = self
                .library
                .get(b"harness_params_size")
                .expect("shim symbol");
            f()
        };
        assert_eq!(size % 8, 0, "the parameters' struct holds doubles only");
        let mut params = vec![f64::NAN; size / 8];
        let mut values = values.to_vec();
        let pointers = [values.as_mut_ptr(), params.as_mut_ptr()];
        self.call("params_new", &pointers, "void");
        params
    }

    /// `crane_<id>_<function>` with these pointers, returning `returns` (`"void"`,
    /// `"double"` or `"int"`).
    pub fn call(&self, function: &str, pointers: &[*mut f64], returns: &str) -> Returns {
        let name = format!("crane_{}_{function}", self.id);
        let lib = &self.library;
        macro_rules! arity {
            ($returns:ty, $wrap:expr) => {
                match pointers.len() {
                    2 => $wrap(call_with!(lib, name, $returns, pointers, 0 1)),
                    3 => $wrap(call_with!(lib, name, $returns, pointers, 0 1 2)),
                    4 => $wrap(call_with!(lib, name, $returns, pointers, 0 1 2 3)),
                    5 => $wrap(call_with!(lib, name, $returns, pointers, 0 1 2 3 4)),
                    6 => $wrap(call_with!(lib, name, $returns, pointers, 0 1 2 3 4 5)),
                    7 => $wrap(call_with!(lib, name, $returns, pointers, 0 1 2 3 4 5 6)),
                    8 => $wrap(call_with!(lib, name, $returns, pointers, 0 1 2 3 4 5 6 7)),
                    n => panic!("{name} takes {n} pointers"),
                }
            };
        }
        match returns {
            "double" => arity!(f64, Returns::Double),
            "int" => arity!(i32, Returns::Code),
            _ => arity!((), |()| Returns::Nothing),
        }
    }

    /// The function `crane_<id>_<function>` itself, of type `F`, for timing without the
    /// lookup.
    ///
    /// # Safety
    /// `F` must be the function's C signature (pointers, and its return type).
    pub unsafe fn function<F: Copy>(&self, function: &str) -> F {
        let name = format!("crane_{}_{function}", self.id);
        // SAFETY: the caller names the signature.
        unsafe { *self.library.get::<F>(name.as_bytes()).expect("symbol") }
    }
}
