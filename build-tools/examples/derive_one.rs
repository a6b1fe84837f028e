//! Runs the pipeline on one model file and prints timing and size: a quick look at a new
//! model without writing it into the workspace.
//!
//! `cargo run --release -p build-tools --example derive_one -- models/x.toml`

fn main() {
    let Some(path) = std::env::args().nth(1) else {
        eprintln!("usage: derive_one MODEL.toml");
        std::process::exit(2);
    };
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("{path}: {e}");
            std::process::exit(2);
        }
    };
    let start = std::time::Instant::now();
    match build_tools::generate_model(&path, &text) {
        Ok(g) => {
            let o = g.mcg_ops;
            println!(
                "{}: {:.1} ms, {} units of work, {} lines, M+C+G {} ops ({} add, {} mul, {} div, {} trig, {} root)",
                g.model.id,
                start.elapsed().as_secs_f64() * 1e3,
                g.work,
                g.source.lines().count(),
                o.total(),
                o.additions,
                o.multiplications,
                o.divisions,
                o.trig,
                o.roots
            );
            for (name, ops) in &g.function_ops {
                println!("  {name}: {} ops", ops.total());
            }
        }
        Err(d) => {
            eprintln!("{d}");
            std::process::exit(1);
        }
    }
}
