//! The bake in every trace mode gives the single-ray bake's bytes (BENCHMARKS.md, "PRT bake:
//! packets and sample sets"): Embree's packets (4, 8, 16, ordered by a counting sort of the
//! directions) and its coherent stream against `SHLIGHT_TRACE=single`'s path, on the res4 bunny,
//! shadowed and interreflected, black and two-sided back faces, with the default Sobol set and
//! the stratified one. The reference is the single-ray bake, which the other tests check against
//! closed forms and against obvhs; the sums of a vertex run in its own sample order, so a
//! packet mode can only differ through a different hit (triangle or barycentrics).
mod common;
use common::load;
use shlight_geometry::{Backend, TraceMode};
use shlight_transfer::bake::BackFaces;
use shlight_transfer::progress::Silent;
use shlight_transfer::{bake, BakeOptions, Mode, Sampler};

#[test]
fn every_trace_mode_bakes_the_single_ray_bytes() {
    if !Backend::Embree.is_available() {
        eprintln!("Embree not compiled in: obvhs traces single rays in every mode, nothing to compare");
        return;
    }
    let mesh = load("bun_zipper_res4.ply");
    let single = mesh.tracer_with(Backend::Embree, TraceMode::Single).expect("tracer");
    let others: Vec<_> = TraceMode::ALL[1..].iter().map(|&m| (m, mesh.tracer_with(Backend::Embree, m).expect("tracer"))).collect();
    for (mode, bounces) in [(Mode::Shadowed, 0), (Mode::Interreflected, 2)] {
        for backfaces in [BackFaces::Black, BackFaces::TwoSided] {
            for sampler in [Sampler::Sobol, Sampler::Stratified] {
                let o = BakeOptions { lmax: 4, mode, bounces, samples: 128, backfaces, sampler: sampler.clone(), ..Default::default() };
                let reference = bake(&mesh, single.as_ref(), &o, &Silent).expect("single-ray bake");
                let what = format!("{} {bounces} bounces, {} back faces, {sampler:?}", mode.name(), backfaces.name());
                // The comparison has something to compare: rays were blocked, hits gathered.
                assert!(reference.stats.blocked_fraction > 0.05, "{what}: blocked fraction {}", reference.stats.blocked_fraction);
                if mode == Mode::Interreflected {
                    assert!(reference.stats.gather_entries > 0, "{what}: no gather entries");
                }
                let bytes = reference.prt.to_bytes().expect("prt bytes");
                for (m, t) in &others {
                    let r = bake(&mesh, t.as_ref(), &o, &Silent).expect("bake");
                    assert!(r.prt.to_bytes().expect("prt bytes") == bytes, "{what}: the {m} bake differs from the single-ray one");
                }
            }
        }
    }
}
