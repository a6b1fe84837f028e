// @generated from models/*.toml by `cargo run --release -p build-tools -- generate`.
// Do not edit: change the model file and regenerate. `cargo run --release -p build-tools -- check` fails while this file is stale.

//! Every generated model, and a registry of them by id.

pub mod overhead_crane_3d;
pub mod pendulum_moving_attachment;
pub mod pendulum_varying_rope;
pub mod simple_pendulum;
pub mod spherical_pendulum;
pub mod spherical_pendulum_moving_attachment;

use crate::runtime::{Erased, Model};

/// Every generated model, ordered by id.
pub static MODELS: &[&dyn Model] = &[
    &Erased::<overhead_crane_3d::OverheadCrane3d, 4>::NEW,
    &Erased::<pendulum_moving_attachment::PendulumMovingAttachment, 2>::NEW,
    &Erased::<pendulum_varying_rope::PendulumVaryingRope, 3>::NEW,
    &Erased::<simple_pendulum::SimplePendulum, 1>::NEW,
    &Erased::<spherical_pendulum::SphericalPendulum, 2>::NEW,
    &Erased::<spherical_pendulum_moving_attachment::SphericalPendulumMovingAttachment, 5>::NEW,
];
