//! Running library calls from Python: the GIL released, Ctrl-C, progress callbacks, thread counts,
//! panics caught.
//!
//! A long call ([`run_long`]) runs the Rust work on a helper thread while the calling (Python)
//! thread waits with the GIL released, waking every 50 ms to run Python's signal handlers
//! (`KeyboardInterrupt` from Ctrl-C) and the optional `progress(stage, done, total)` callback. An
//! exception from either sets the [`Ticker`]'s cancel flag, which the bake loops poll between
//! chunks of vertices; the call then raises that exception once the work has stopped. Callbacks
//! therefore always run on the thread that made the call, holding the GIL.
use crate::errors::{panic_error, Result};
use pyo3::prelude::*;
use std::collections::HashMap;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Condvar, Mutex, OnceLock};
use std::time::Duration;

/// Progress state shared between the worker threads (which advance it) and the calling thread
/// (which reports it and may cancel).
#[derive(Default)]
pub struct Ticker {
    stage: Mutex<String>,
    total: AtomicU64,
    done: AtomicU64,
    cancel: AtomicBool,
}

impl Ticker {
    /// Start a stage of `total` units.
    pub fn start(&self, name: &str, total: u64) {
        if let Ok(mut s) = self.stage.lock() {
            *s = name.to_string();
        }
        self.done.store(0, Ordering::Relaxed);
        self.total.store(total, Ordering::Relaxed);
    }
    pub fn add(&self, n: u64) {
        self.done.fetch_add(n, Ordering::Relaxed);
    }
    pub fn is_cancelled(&self) -> bool {
        self.cancel.load(Ordering::Relaxed)
    }
    fn snapshot(&self) -> (String, u64, u64) {
        let s = self.stage.lock().map(|s| s.clone()).unwrap_or_default();
        (s, self.done.load(Ordering::Relaxed), self.total.load(Ordering::Relaxed))
    }
}

impl shlight_transfer::progress::Progress for Ticker {
    fn stage(&self, name: &str, total: u64, _unit: &str) {
        self.start(name, total);
    }
    fn advance(&self, n: u64) {
        self.add(n);
    }
    fn finish_stage(&self) {}
    fn cancelled(&self) -> bool {
        self.is_cancelled()
    }
}

/// A rayon pool of `threads` threads (cached: one pool per distinct count).
pub fn pool(threads: usize) -> PyResult<Arc<rayon::ThreadPool>> {
    static POOLS: OnceLock<Mutex<HashMap<usize, Arc<rayon::ThreadPool>>>> = OnceLock::new();
    if threads == 0 || threads > 1024 {
        return Err(pyo3::exceptions::PyValueError::new_err(format!("threads={threads} is out of range (1..=1024, or None for all cores)")));
    }
    let mut pools = POOLS.get_or_init(Default::default).lock().map_err(|_| pyo3::exceptions::PyRuntimeError::new_err("thread pool cache poisoned"))?;
    if let Some(p) = pools.get(&threads) {
        return Ok(p.clone());
    }
    let p = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .thread_name(move |i| format!("shlight-{threads}-{i}"))
        .build()
        .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(format!("cannot start {threads} threads: {e}")))?;
    let p = Arc::new(p);
    pools.insert(threads, p.clone());
    Ok(p)
}

/// A short call: `f` with the GIL released, in the chosen pool, panics caught.
pub fn run_short<T: Send>(py: Python<'_>, threads: Option<usize>, f: impl FnOnce() -> Result<T> + Send) -> PyResult<T> {
    let pool = threads.map(pool).transpose()?;
    let r = py.detach(|| {
        catch_unwind(AssertUnwindSafe(|| match &pool {
            Some(p) => p.install(f),
            None => f(),
        }))
    });
    match r {
        Ok(Ok(v)) => Ok(v),
        Ok(Err(e)) => Err(e.0),
        Err(p) => Err(panic_error(p)),
    }
}

/// `f` with the GIL held, panics caught (for calls too small to be worth releasing the GIL).
pub fn run_here<T>(f: impl FnOnce() -> Result<T>) -> PyResult<T> {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(Ok(v)) => Ok(v),
        Ok(Err(e)) => Err(e.0),
        Err(p) => Err(panic_error(p)),
    }
}

struct Done {
    flag: Mutex<bool>,
    cv: Condvar,
}

/// A long call: `f` on a helper thread (in the pool for `threads`), the GIL released; the
/// calling thread polls Ctrl-C and calls `progress(stage, done, total)` about 20 times a second
/// and once at the end. See the module docs.
pub fn run_long<T: Send>(
    py: Python<'_>,
    progress: Option<&Bound<'_, PyAny>>,
    threads: Option<usize>,
    f: impl FnOnce(&Ticker) -> Result<T> + Send,
) -> PyResult<T> {
    let pool = threads.map(pool).transpose()?;
    let ticker = Ticker::default();
    let done = Done { flag: Mutex::new(false), cv: Condvar::new() };
    let (outcome, raised) = std::thread::scope(|s| {
        let worker = s.spawn(|| {
            let r = catch_unwind(AssertUnwindSafe(|| match &pool {
                Some(p) => p.install(|| f(&ticker)),
                None => f(&ticker),
            }));
            if let Ok(mut d) = done.flag.lock() {
                *d = true;
            }
            done.cv.notify_all();
            r
        });
        let mut raised: Option<PyErr> = None;
        loop {
            let finished = py.detach(|| {
                let Ok(d) = done.flag.lock() else { return true };
                match done.cv.wait_timeout_while(d, Duration::from_millis(50), |d| !*d) {
                    Ok((d, _)) => *d,
                    Err(_) => true,
                }
            });
            if finished {
                break;
            }
            if raised.is_none() {
                let r = py.check_signals().and_then(|_| report(py, progress, &ticker));
                if let Err(e) = r {
                    raised = Some(e);
                    ticker.cancel.store(true, Ordering::Relaxed);
                }
            }
        }
        // The worker catches its own panics, so joining cannot fail.
        (worker.join().unwrap_or_else(|p| Err(p)), raised)
    });
    if let Some(e) = raised {
        return Err(e);
    }
    match outcome {
        Ok(Ok(v)) => {
            report(py, progress, &ticker)?;
            Ok(v)
        }
        Ok(Err(e)) => Err(e.0),
        Err(p) => Err(panic_error(p)),
    }
}

fn report(py: Python<'_>, progress: Option<&Bound<'_, PyAny>>, ticker: &Ticker) -> PyResult<()> {
    if let Some(cb) = progress {
        let (stage, done, total) = ticker.snapshot();
        let _ = py;
        cb.call1((stage, done, total))?;
    }
    Ok(())
}

/// The number of threads a call with `threads=None` uses (rayon's global pool: all cores, or
/// `RAYON_NUM_THREADS` when set before the first call).
#[pyfunction]
fn default_threads() -> usize {
    rayon::current_num_threads()
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(default_threads, m)?)?;
    Ok(())
}
