//! What the benchmarks share: loading CasADi's generated C, alternating timing rounds, and
//! writing one benchmark's section of `docs/performance.md` without touching the others'.

use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

/// The signature of a function CasADi generates: `f(arg, res, iw, w, mem)`.
pub type CasadiEval =
    unsafe extern "C" fn(*const *const f64, *const *mut f64, *mut i64, *mut f64, i32) -> i32;

/// A CasADi-generated function compiled with gcc -O3 and loaded, with the work sizes it
/// reports (`sz_arg`, `sz_res`, `sz_iw`, `sz_w`).
pub struct CasadiFunction {
    _library: libloading::Library,
    /// The function.
    pub eval: CasadiEval,
    /// Its work sizes.
    pub sizes: [i64; 4],
}

/// Runs `compiler` (which writes the shared library `so`) and loads the result.
pub fn compile_and_load(mut compiler: Command, so: &Path) -> Result<libloading::Library, String> {
    let name = compiler.get_program().to_string_lossy().into_owned();
    let status = compiler.status().map_err(|e| format!("{name}: {e}"))?;
    if !status.success() {
        return Err(format!("{name} failed to build {}", so.display()));
    }
    // SAFETY: loading runs no initialisers beyond those of the generated code built above.
    unsafe { libloading::Library::new(so) }.map_err(|e| e.to_string())
}

/// Compiles CasADi's C file `c_file` with `gcc -O3` into `so` and loads its function `name`.
pub fn load_casadi(c_file: &Path, so: &Path, name: &str) -> Result<CasadiFunction, String> {
    let mut gcc = Command::new("gcc");
    gcc.args(["-O3", "-shared", "-fPIC", "-o"])
        .arg(so)
        .arg(c_file);
    let library = compile_and_load(gcc, so)?;
    // SAFETY: the library is CasADi's generated C, used through the signatures CasADi
    // documents for it.
    unsafe {
        let eval = *library
            .get::<CasadiEval>(name.as_bytes())
            .map_err(|e| e.to_string())?;
        let work = *library
            .get::<unsafe extern "C" fn(*mut i64, *mut i64, *mut i64, *mut i64) -> i32>(
                format!("{name}_work").as_bytes(),
            )
            .map_err(|e| e.to_string())?;
        let mut sizes = [0i64; 4];
        let [a, r, i, w] = &mut sizes;
        if work(a, r, i, w) != 0 {
            return Err(format!("{name}_work failed"));
        }
        Ok(CasadiFunction {
            _library: library,
            eval,
            sizes,
        })
    }
}

impl CasadiFunction {
    /// Calls the function on `inputs` (each a column-major slice), writing `outputs`; an
    /// error when it reports one.
    pub fn call(
        &self,
        inputs: &[&[f64]],
        outputs: &mut [&mut [f64]],
        iw: &mut [i64],
        w: &mut [f64],
    ) -> Result<(), String> {
        let mut arg: Vec<*const f64> = inputs.iter().map(|x| x.as_ptr()).collect();
        arg.resize((self.sizes[0] as usize).max(arg.len()), std::ptr::null());
        let mut res: Vec<*mut f64> = outputs.iter_mut().map(|x| x.as_mut_ptr()).collect();
        res.resize(
            (self.sizes[1] as usize).max(res.len()),
            std::ptr::null_mut(),
        );
        // SAFETY: every pointer points at a buffer of the size CasADi's sparsity gives, and
        // iw, w hold at least the work sizes it reports.
        let status = unsafe {
            (self.eval)(
                arg.as_ptr(),
                res.as_ptr(),
                iw.as_mut_ptr(),
                w.as_mut_ptr(),
                0,
            )
        };
        if status == 0 {
            Ok(())
        } else {
            Err(format!("CasADi's function returned {status}"))
        }
    }

    /// Work buffers of the sizes the function reports.
    pub fn work(&self) -> (Vec<i64>, Vec<f64>) {
        (
            vec![0; (self.sizes[2] as usize).max(1)],
            vec![0.0; (self.sizes[3] as usize).max(1)],
        )
    }
}

/// Median time per call of `ours` and `theirs` over `rounds` alternating rounds of `calls`
/// calls each, in nanoseconds: alternation lets drift in the machine's speed affect both alike.
pub fn alternate(
    rounds: usize,
    calls: usize,
    mut ours: impl FnMut(),
    mut theirs: impl FnMut(),
) -> (f64, f64) {
    let (mut a, mut b): (Vec<Duration>, Vec<Duration>) = (Vec::new(), Vec::new());
    for _ in 0..rounds {
        let start = Instant::now();
        ours();
        a.push(start.elapsed());
        let start = Instant::now();
        theirs();
        b.push(start.elapsed());
    }
    a.sort();
    b.sort();
    let per_call = |d: Duration| d.as_nanos() as f64 / calls as f64;
    (per_call(a[rounds / 2]), per_call(b[rounds / 2]))
}

/// `document` with the section that starts at the line `heading` (e.g. `## Simulation`)
/// replaced by `section`, up to the next `## ` heading; appended when it is not there. Each
/// benchmark owns one section, so none of them can drop another's.
pub fn replace_section(document: &str, heading: &str, section: &str) -> String {
    let lines: Vec<&str> = document.trim_end().lines().collect();
    let section = section.trim_end();
    let Some(start) = lines.iter().position(|l| *l == heading) else {
        return format!("{}\n\n{section}\n", document.trim_end());
    };
    let end = lines[start + 1..]
        .iter()
        .position(|l| l.starts_with("## "))
        .map_or(lines.len(), |at| start + 1 + at);
    let before = lines[..start].join("\n");
    let after = lines[end..].join("\n");
    let mut out = format!("{}\n\n{section}\n", before.trim_end());
    if !after.is_empty() {
        out.push('\n');
        out.push_str(&after);
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::replace_section;

    #[test]
    fn a_section_is_replaced_in_place_and_the_others_are_kept() {
        let doc = "# P\n\nintro\n\n## A\n\nold a\n\n## B\n\nold b\n";
        let out = replace_section(doc, "## A", "## A\n\nnew a\n");
        assert_eq!(out, "# P\n\nintro\n\n## A\n\nnew a\n\n## B\n\nold b\n");
        let out = replace_section(doc, "## B", "## B\n\nnew b");
        assert_eq!(out, "# P\n\nintro\n\n## A\n\nold a\n\n## B\n\nnew b\n");
        let out = replace_section(doc, "## C", "## C\n\nc");
        assert_eq!(
            out,
            "# P\n\nintro\n\n## A\n\nold a\n\n## B\n\nold b\n\n## C\n\nc\n"
        );
    }
}
