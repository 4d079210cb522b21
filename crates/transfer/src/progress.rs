//! Progress reporting for long bakes: a small trait the baker calls, a silent implementation,
//! and an `indicatif` bar (rays/s and time left) that draws only when stderr is a terminal.
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressState, ProgressStyle};
use std::io::IsTerminal;
use std::sync::Mutex;

/// What the baker tells its caller. Called from worker threads: implementations must be cheap
/// and thread-safe.
pub trait Progress: Sync {
    /// A new stage starts with `total` units of work (`unit`: "rays" or "vertices").
    fn stage(&self, name: &str, total: u64, unit: &str);
    /// `n` more units are done.
    fn advance(&self, n: u64);
    /// The current stage is over.
    fn finish_stage(&self);
    /// Whether the caller asked to stop (Ctrl-C in Python, say). The baker polls it between
    /// chunks of vertices and then returns [`crate::TransferError::interrupted`].
    fn cancelled(&self) -> bool {
        false
    }
}

/// Reports nothing.
pub struct Silent;

impl Progress for Silent {
    fn stage(&self, _: &str, _: u64, _: &str) {}
    fn advance(&self, _: u64) {}
    fn finish_stage(&self) {}
}

/// A terminal progress bar on stderr (hidden when stderr is not a terminal or when `quiet`).
pub struct TerminalBar {
    bar: Mutex<Option<ProgressBar>>,
    enabled: bool,
}

impl TerminalBar {
    pub fn new(quiet: bool) -> Self {
        TerminalBar { bar: Mutex::new(None), enabled: !quiet && std::io::stderr().is_terminal() }
    }
}

impl Progress for TerminalBar {
    fn stage(&self, name: &str, total: u64, unit: &str) {
        if !self.enabled {
            return;
        }
        let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
        let tmpl = format!("{{msg:>16}} [{{bar:30}}] {{human_pos}}/{{human_len}} {unit}, {{rate}} {unit}/s, eta {{eta}}");
        if let Ok(style) = ProgressStyle::with_template(&tmpl) {
            let rate = |st: &ProgressState, w: &mut dyn std::fmt::Write| {
                let r = st.per_sec();
                let _ = if r >= 1e6 { write!(w, "{:.2} M", r / 1e6) } else if r >= 1e3 { write!(w, "{:.1} k", r / 1e3) } else { write!(w, "{r:.0}") };
            };
            bar.set_style(style.with_key("rate", rate).progress_chars("=> "));
        }
        bar.set_message(name.to_string());
        if let Ok(mut b) = self.bar.lock() {
            if let Some(old) = b.take() {
                old.finish();
            }
            *b = Some(bar);
        }
    }
    fn advance(&self, n: u64) {
        if !self.enabled {
            return;
        }
        if let Ok(b) = self.bar.lock() {
            if let Some(bar) = b.as_ref() {
                bar.inc(n);
            }
        }
    }
    fn finish_stage(&self) {
        if let Ok(mut b) = self.bar.lock() {
            if let Some(bar) = b.take() {
                bar.finish();
            }
        }
    }
}
