//! The README's command blocks run top to bottom as written (issue 16, item 8).
//!
//! Every ```sh / ```bash block of README.md is split into commands (comment lines dropped, `\`
//! continuations joined) and each runs unmodified through `bash -c` in one temporary folder, in
//! order, with the built `shlight` first on PATH: the folder holds a link `data` to the
//! repository's data/, so the tour's `data/...` paths resolve as in a fresh clone and the files
//! each command writes are read by the later ones (grace.json, bunny.prt, ir.exr, cov.png, ...).
//! A command fails the test when it exits non-zero, runs past [`COMMAND_LIMIT`], or writes
//! "deprecated" on stderr (the README must use the canonical spelling of every flag).
//!
//! Two commands are skipped, the Quick start's: `cargo run --release -- demo` (a build plus the
//! full demo, which the tour runs again as `shlight demo`) and `bash .ci/run` (the whole test
//! suite, this test included: running it from inside itself would be circular). The test checks
//! that those are the only ones it skips.
//!
//! `shlight view` without `--export` serves until stopped: it must print its URL on stdout and
//! answer an HTTP GET of it, then it is stopped. `--open` calls `xdg-open`, which is a stub on
//! this test's PATH that records the URL (no browser is started).
use std::io::{BufRead, BufReader, Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// The longest a command may take (or a server to print its URL) before the test fails.
const COMMAND_LIMIT: Duration = Duration::from_secs(180);

/// The Quick start's commands, not run (see the module comment).
const SKIPPED: [&str; 2] = ["cargo run --release -- demo", "bash .ci/run"];

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().expect("repository root")
}

/// The commands of every ```sh / ```bash block, in order: comment and blank lines dropped,
/// lines ending in `\` joined with the next (the backslash and newline removed, as bash does).
fn commands(readme: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut in_block = false;
    let mut pending = String::new();
    for line in readme.lines() {
        let t = line.trim_end();
        if !in_block {
            if t == "```sh" || t == "```bash" {
                in_block = true;
            }
            continue;
        }
        if t.trim_start().starts_with("```") {
            assert!(pending.is_empty(), "README: a command block ends in a `\\` continuation");
            in_block = false;
            continue;
        }
        if pending.is_empty() && (t.trim().is_empty() || t.trim_start().starts_with('#')) {
            continue;
        }
        match t.strip_suffix('\\') {
            Some(head) => pending.push_str(head),
            None => {
                pending.push_str(t);
                out.push(std::mem::take(&mut pending).trim().to_string());
            }
        }
    }
    assert!(!in_block, "README: an unclosed command block");
    out
}

#[test]
fn commands_are_split_as_bash_reads_them() {
    let md = "text\n```sh\n# a comment\nshlight a --x 1   # trailing\n\nshlight b \\\n    --y 2\n```\n```python\nnot run\n```\n```bash\nshlight c\n```\n";
    assert_eq!(commands(md), ["shlight a --x 1   # trailing", "shlight b     --y 2", "shlight c"]);
}

/// A `shlight view` that serves (no `--export`).
fn serves(cmd: &str) -> bool {
    cmd.starts_with("shlight view ") && !cmd.contains("--export")
}

fn tail(bytes: &[u8]) -> String {
    let s = String::from_utf8_lossy(bytes);
    let lines: Vec<&str> = s.lines().collect();
    lines[lines.len().saturating_sub(15)..].join("\n")
}

/// Run `cmd` to completion (killed past the limit); (exit code, stdout, stderr).
fn run(cmd: &str, dir: &Path, path: &str) -> (Option<i32>, Vec<u8>, Vec<u8>) {
    let mut child = Command::new("bash")
        .args(["-o", "pipefail", "-c", cmd])
        .current_dir(dir)
        .env("PATH", path)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("bash runs");
    let (mut so, mut se) = (child.stdout.take().unwrap(), child.stderr.take().unwrap());
    let out = std::thread::spawn(move || {
        let mut b = Vec::new();
        so.read_to_end(&mut b).ok();
        b
    });
    let err = std::thread::spawn(move || {
        let mut b = Vec::new();
        se.read_to_end(&mut b).ok();
        b
    });
    let t = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().expect("wait") {
            break s.code();
        }
        if t.elapsed() > COMMAND_LIMIT {
            child.kill().ok();
            child.wait().ok();
            break None;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    (status, out.join().unwrap(), err.join().unwrap())
}

/// Start a serving `shlight view`, wait for its URL on stdout, GET it, stop it; (URL, stderr).
fn run_server(cmd: &str, dir: &Path, path: &str) -> Result<(String, String), String> {
    // `exec` so that the child is shlight itself and stopping it stops the server.
    let mut child = Command::new("bash")
        .args(["-c", &format!("exec {cmd}")])
        .current_dir(dir)
        .env("PATH", path)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("bash runs");
    let so = child.stdout.take().unwrap();
    let mut se = child.stderr.take().unwrap();
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let mut line = String::new();
        let _ = BufReader::new(so).read_line(&mut line);
        let _ = tx.send(line);
    });
    let err = std::thread::spawn(move || {
        let mut b = Vec::new();
        se.read_to_end(&mut b).ok();
        b
    });
    let line = rx.recv_timeout(COMMAND_LIMIT);
    let result = match line {
        Ok(l) if l.trim().starts_with("http://127.0.0.1:") => {
            let url = l.trim().to_string();
            http_get_status(&url).map(|code| (url, code))
        }
        Ok(l) => Err(format!("printed {l:?} instead of a URL (exit {:?})", child.try_wait().ok().flatten().map(|s| s.code()))),
        Err(_) => Err(format!("no URL on stdout within {COMMAND_LIMIT:?}")),
    };
    child.kill().ok();
    child.wait().ok();
    let stderr = String::from_utf8_lossy(&err.join().unwrap()).into_owned();
    match result {
        Ok((url, 200)) => Ok((url, stderr)),
        Ok((url, code)) => Err(format!("GET {url} answered {code}\n{stderr}")),
        Err(e) => Err(format!("{e}\n{stderr}")),
    }
}

/// The status code of `GET url` (`http://127.0.0.1:PORT/...`), over a plain TCP connection.
fn http_get_status(url: &str) -> Result<u16, String> {
    let rest = url.strip_prefix("http://").ok_or("not http")?;
    let (host, path) = rest.split_once('/').map(|(h, p)| (h, format!("/{p}"))).unwrap_or((rest, "/".into()));
    let mut s = std::net::TcpStream::connect(host).map_err(|e| format!("connect {host}: {e}"))?;
    s.set_read_timeout(Some(Duration::from_secs(30))).ok();
    write!(s, "GET {path} HTTP/1.1\r\nHost: {host}\r\nConnection: close\r\n\r\n").map_err(|e| e.to_string())?;
    let mut first = String::new();
    BufReader::new(s).read_line(&mut first).map_err(|e| e.to_string())?;
    first.split_whitespace().nth(1).and_then(|c| c.parse().ok()).ok_or(format!("bad status line {first:?}"))
}

#[test]
fn readme_command_blocks_run_as_written() {
    let root = repo();
    let readme = std::fs::read_to_string(root.join("README.md")).expect("README.md");
    let all = commands(&readme);
    let skipped: Vec<&String> = all.iter().filter(|c| SKIPPED.iter().any(|s| c.starts_with(s))).collect();
    assert_eq!(skipped.len(), SKIPPED.len(), "the Quick start's commands changed: {skipped:?}; update SKIPPED");
    let cmds: Vec<&String> = all.iter().filter(|c| !SKIPPED.iter().any(|s| c.starts_with(s))).collect();
    assert!(cmds.len() >= 20, "only {} commands found in README.md", cmds.len());
    for c in &cmds {
        assert!(c.starts_with("shlight "), "README command not run through shlight: {c}");
    }

    // The temporary folder: data/ as in a clone, a bin/ with the stub xdg-open.
    let dir = std::env::temp_dir().join(format!("shlight-readme-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join(".bin")).unwrap();
    std::os::unix::fs::symlink(root.join("data"), dir.join("data")).unwrap();
    let opened = dir.join(".bin/opened.txt");
    let stub = dir.join(".bin/xdg-open");
    std::fs::write(&stub, format!("#!/bin/sh\necho \"$1\" >> '{}'\n", opened.display())).unwrap();
    {
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&stub, std::fs::Permissions::from_mode(0o755)).unwrap();
    }
    let bin = Path::new(env!("CARGO_BIN_EXE_shlight")).parent().unwrap();
    let path = format!("{}:{}:{}", bin.display(), dir.join(".bin").display(), std::env::var("PATH").unwrap_or_default());

    let t_all = Instant::now();
    let mut failures = Vec::new();
    for cmd in &cmds {
        let t = Instant::now();
        let (ok, stderr, what) = if serves(cmd) {
            match run_server(cmd, &dir, &path) {
                Ok((url, stderr)) => {
                    // shlight starts xdg-open after printing the URL: give the stub a moment.
                    let opened_url = || std::fs::read_to_string(&opened).unwrap_or_default().lines().any(|l| l == url);
                    let t_open = Instant::now();
                    while cmd.contains("--open") && !opened_url() && t_open.elapsed() < Duration::from_secs(10) {
                        std::thread::sleep(Duration::from_millis(50));
                    }
                    if cmd.contains("--open") && !opened_url() {
                        (false, stderr, format!("--open did not call xdg-open with {url}"))
                    } else {
                        (true, stderr, format!("served {url}"))
                    }
                }
                Err(e) => (false, e, "did not serve".into()),
            }
        } else {
            let (code, out, err) = run(cmd, &dir, &path);
            let what = match code {
                Some(0) => "exit 0".to_string(),
                Some(c) => format!("exit {c}"),
                None => format!("killed after {COMMAND_LIMIT:?}"),
            };
            let e = String::from_utf8_lossy(&err).into_owned();
            let msg = if code == Some(0) { e } else { format!("{e}\nstdout:\n{}", tail(&out)) };
            (code == Some(0), msg, what)
        };
        println!("{:6.2} s  {what:<40} {cmd}", t.elapsed().as_secs_f64());
        if !ok {
            failures.push(format!("{cmd}\n  {what}\n{}", stderr));
        } else if stderr.to_ascii_lowercase().contains("deprecated") {
            failures.push(format!("{cmd}\n  uses a deprecated spelling:\n{stderr}"));
        }
    }
    println!("{:6.2} s  all {} commands", t_all.elapsed().as_secs_f64(), cmds.len());
    if failures.is_empty() {
        let _ = std::fs::remove_dir_all(&dir);
    }
    assert!(failures.is_empty(), "{} README command(s) failed (folder {}):\n\n{}", failures.len(), dir.display(), failures.join("\n\n"));
}
