//! `shlight._shlight`: the native module of the `shlight` Python package. A thin layer over the
//! Rust crates: check and borrow numpy arrays, release the GIL, call the library, hand results
//! back as numpy arrays that own the Rust buffers (no copy). No logic of its own.
//!
//! Conventions every binding follows (docs/python.md says the same for users):
//! * Large array inputs (directions, images, meshes, transfer) must be C-contiguous arrays of
//!   the documented dtype; anything else is a `TypeError`/`ValueError` that says how to fix it
//!   (never a silent copy). Small inputs (coefficients, 3×3 matrices, colours) go through
//!   `numpy.asarray` once.
//! * Every call that can take long runs with the GIL released, polls Ctrl-C and reports progress
//!   through an optional `progress(stage, done, total)` callback, both on the calling thread
//!   ([`call::run_long`]).
//! * Errors are Python exceptions carrying the CLI's messages ([`errors`]); a Rust panic is caught
//!   and raised as `RuntimeError`, never unwinding into the interpreter.
// `multiple-pymethods` (inventory) expands a cfg on target_os values this toolchain does not list.
#![allow(unexpected_cfgs)]
use pyo3::prelude::*;

mod arrays;
mod call;
mod errors;
mod export;
mod glossy;
mod maps;
mod mesh;
mod prt;
mod relight;
mod render;
mod sh;

#[pymodule]
fn _shlight(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("MAX_LMAX", shlight_sh::MAX_LMAX)?;
    m.add("embree_version", shlight_geometry::embree_version())?;
    m.add("backends", shlight_geometry::Backend::available().iter().map(|b| b.name()).collect::<Vec<_>>())?;
    call::register(m)?;
    sh::register(m)?;
    mesh::register(m)?;
    prt::register(m)?;
    maps::register(m)?;
    relight::register(m)?;
    glossy::register(m)?;
    render::register(m)?;
    export::register(m)?;
    Ok(())
}
