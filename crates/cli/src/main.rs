//! `shlight`: the command line. A thin layer over [`shlight::run`]: parse arguments, run, map
//! the outcome to an exit code: 0 success, 1 failure, 2 usage error (an unknown option, clap's
//! own code, or an option value that does not parse: [`shlight::common::UsageError`]), 130 on
//! SIGINT, SIGTERM or SIGHUP (after deleting every temporary output file).
use clap::{CommandFactory, FromArgMatches};

fn main() {
    install_panic_hook();
    install_signal_handler();
    let version: &'static str = Box::leak(shlight::version_line().into_boxed_str());
    let args: Vec<std::ffi::OsString> = std::env::args_os().collect();
    // Old spellings still parse (hidden aliases); each use is named on stderr.
    for w in shlight::common::deprecation_warnings(&shlight::Cli::command(), &args) {
        eprintln!("{w}");
    }
    let matches = shlight::Cli::command().version(version).get_matches_from(args);
    let cli = match shlight::Cli::from_arg_matches(&matches) {
        Ok(cli) => cli,
        Err(e) => e.exit(),
    };
    // A panic is a bug; the hook has printed it. Unwinding to here drops every `Outputs`, which
    // deletes the temporary files, and the process exits 1 rather than 101.
    let code = match std::panic::catch_unwind(|| {
        // The test hook of this safety net (crates/cli/tests/cli_robust.rs): a deliberate panic
        // in place of the command.
        if std::env::var_os("SHLIGHT_TEST_PANIC").is_some() {
            panic!("deliberate panic (SHLIGHT_TEST_PANIC is set)");
        }
        shlight::run(cli)
    }) {
        Ok(Ok(())) => 0,
        Ok(Err(e)) => {
            eprintln!("shlight: error: {e:#}");
            if shlight::common::is_usage_error(&e) {
                2
            } else {
                1
            }
        }
        Err(_) => 1,
    };
    shlight::common::remove_staged_files();
    std::process::exit(code);
}

/// The safety net: a panic prints one line with its message and where, and a line asking for a
/// report, instead of Rust's backtrace hint.
fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        let msg = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown panic".into());
        let at = info.location().map(|l| format!(" at {}:{}", l.file(), l.line())).unwrap_or_default();
        eprintln!("shlight: internal error: {msg}{at}");
        eprintln!("shlight: this is a bug in shlight; please report it with the command line that caused it");
    }));
}

/// SIGINT, SIGTERM and SIGHUP: delete the temporary files of outputs not yet renamed into place
/// (so an interrupted command leaves no partial file and the previous output intact), then exit.
fn install_signal_handler() {
    let _ = ctrlc::set_handler(|| {
        shlight::common::remove_staged_files();
        eprintln!("shlight: interrupted; no output written");
        std::process::exit(130);
    });
}
