//! Shared pieces of the workspace tests: state sampling inside each model's domain,
//! independent reference computations (dual numbers, finite differences, an integrator),
//! and the papers' printed equations transcribed by hand.
//!
//! Every comparison of computed values with reference values goes through
//! [`checks::close`]: relative to a stated scale, with an absolute floor of 1.

/// The workspace's root directory: every test, benchmark and fixture path is relative to it.
pub fn workspace_root() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the tests crate is inside the workspace")
        .to_path_buf()
}

pub mod bench;
pub mod c_side;
pub mod checks;
pub mod sampling;
pub mod twins;

/// What the papers print, transcribed by hand; compared with the derived models in
/// `tests/papers.rs`.
pub mod printed {
    pub mod bifilar_crane_payload;
    pub mod double_pendulum_crane;
    pub mod knuckle_boom_crane;
    pub mod overhead_crane_3d;
    pub mod working_note;
}
