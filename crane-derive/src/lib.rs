//! Compile-time front end for crane models (a proc-macro over the `build-tools` pipeline).
//!
//! The macro itself arrives with its own issue; until then this crate only reserves the
//! name and builds, so the workspace layout is the final one.
