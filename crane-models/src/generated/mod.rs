// @generated from models/*.toml by `cargo run --release -p build-tools -- generate`.
// Do not edit: change the model file and regenerate. `cargo run --release -p build-tools -- check` fails while this file is stale.

//! Every generated model, and a registry of them by id.

#[rustfmt::skip]
pub mod bifilar_crane_payload;

#[rustfmt::skip]
pub mod double_pendulum_crane;

#[rustfmt::skip]
pub mod knuckle_boom_crane;

#[rustfmt::skip]
pub mod overhead_crane_3d;

#[rustfmt::skip]
pub mod overhead_crane_winch;

#[rustfmt::skip]
pub mod pendulum_moving_attachment;

#[rustfmt::skip]
pub mod pendulum_varying_rope;

#[rustfmt::skip]
pub mod simple_pendulum;

#[rustfmt::skip]
pub mod spherical_pendulum;

#[rustfmt::skip]
pub mod spherical_pendulum_moving_attachment;

#[rustfmt::skip]
pub mod tower_crane_drag;

use crate::runtime::{Erased, Model, ModelVisitor};

/// Every generated model, ordered by id.
pub static MODELS: &[&dyn Model] = &[
    &Erased::<bifilar_crane_payload::BifilarCranePayload, 7>::NEW,
    &Erased::<double_pendulum_crane::DoublePendulumCrane, 4>::NEW,
    &Erased::<knuckle_boom_crane::KnuckleBoomCrane, 6>::NEW,
    &Erased::<overhead_crane_3d::OverheadCrane3d, 4>::NEW,
    &Erased::<overhead_crane_winch::OverheadCraneWinch, 5>::NEW,
    &Erased::<pendulum_moving_attachment::PendulumMovingAttachment, 2>::NEW,
    &Erased::<pendulum_varying_rope::PendulumVaryingRope, 3>::NEW,
    &Erased::<simple_pendulum::SimplePendulum, 1>::NEW,
    &Erased::<spherical_pendulum::SphericalPendulum, 2>::NEW,
    &Erased::<
        spherical_pendulum_moving_attachment::SphericalPendulumMovingAttachment,
        5,
    >::NEW,
    &Erased::<tower_crane_drag::TowerCraneDrag, 4>::NEW,
];
/// Runs `visitor` on the model with this id, as a type; `None` for an unknown id.
pub fn visit<V: ModelVisitor>(id: &str, visitor: V) -> Option<V::Output> {
    match id {
        "bifilar_crane_payload" => {
            Some(visitor.visit::<bifilar_crane_payload::BifilarCranePayload, 7>())
        }
        "double_pendulum_crane" => {
            Some(visitor.visit::<double_pendulum_crane::DoublePendulumCrane, 4>())
        }
        "knuckle_boom_crane" => {
            Some(visitor.visit::<knuckle_boom_crane::KnuckleBoomCrane, 6>())
        }
        "overhead_crane_3d" => {
            Some(visitor.visit::<overhead_crane_3d::OverheadCrane3d, 4>())
        }
        "overhead_crane_winch" => {
            Some(visitor.visit::<overhead_crane_winch::OverheadCraneWinch, 5>())
        }
        "pendulum_moving_attachment" => {
            Some(
                visitor
                    .visit::<pendulum_moving_attachment::PendulumMovingAttachment, 2>(),
            )
        }
        "pendulum_varying_rope" => {
            Some(visitor.visit::<pendulum_varying_rope::PendulumVaryingRope, 3>())
        }
        "simple_pendulum" => Some(visitor.visit::<simple_pendulum::SimplePendulum, 1>()),
        "spherical_pendulum" => {
            Some(visitor.visit::<spherical_pendulum::SphericalPendulum, 2>())
        }
        "spherical_pendulum_moving_attachment" => {
            Some(
                visitor
                    .visit::<
                        spherical_pendulum_moving_attachment::SphericalPendulumMovingAttachment,
                        5,
                    >(),
            )
        }
        "tower_crane_drag" => {
            Some(visitor.visit::<tower_crane_drag::TowerCraneDrag, 4>())
        }
        _ => None,
    }
}

/// Invokes `$callback!(module, Type, N)` for every generated model, so generic code
/// (tests, benchmarks) covers a new model without being edited.
#[macro_export]
macro_rules! for_each_model {
    ($callback:ident) => {
        $callback!(bifilar_crane_payload, BifilarCranePayload, 7);
        $callback!(double_pendulum_crane, DoublePendulumCrane, 4);
        $callback!(knuckle_boom_crane, KnuckleBoomCrane, 6);
        $callback!(overhead_crane_3d, OverheadCrane3d, 4);
        $callback!(overhead_crane_winch, OverheadCraneWinch, 5);
        $callback!(pendulum_moving_attachment, PendulumMovingAttachment, 2);
        $callback!(pendulum_varying_rope, PendulumVaryingRope, 3);
        $callback!(simple_pendulum, SimplePendulum, 1);
        $callback!(spherical_pendulum, SphericalPendulum, 2);
        $callback!(spherical_pendulum_moving_attachment, SphericalPendulumMovingAttachment, 5);
        $callback!(tower_crane_drag, TowerCraneDrag, 4);
    };
}
