//! SIGINT at any moment leaves nothing half-written (issue 8, item 2; the
//! gap left by the last session: the output-path probe of a plot-only
//! write). The same command is interrupted after a sweep of delays covering
//! its whole life (start-up, path checks, computing, writing, renaming);
//! after each, no hidden `.partial` file is left anywhere under the output,
//! and an interrupted run (exit 130) has no file that looks complete.
//!
//! The outcome does not depend on where the signal lands: the program holds
//! its outputs' renames and does them together as it exits, under the
//! signal handler's lock (`elektrail::output::finish`). A SIGINT after the
//! last rename used to exit 130 beside a complete SVG: this file's plot-only
//! sweep repeated 200 times failed 3 of its 2800 runs, a 0–80 ms sweep in
//! 0.5 ms steps 4 of 4000; with the held renames 0 and 0 (session 7).

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const TINY: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/campaign_tiny.toml");

fn tmp(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("interrupts")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Every `.partial` file under `d` (recursively).
fn partials(d: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![d.to_path_buf()];
    while let Some(p) = stack.pop() {
        for e in std::fs::read_dir(&p).into_iter().flatten().flatten() {
            let q = e.path();
            if q.is_dir() {
                stack.push(q);
            } else if q.to_string_lossy().ends_with(".partial") {
                out.push(q);
            }
        }
    }
    out
}

/// Run `cmd`, send SIGINT after `delay`, return the exit code (`None`: the
/// signal came before the handler was installed, at start-up).
fn interrupt_after(mut cmd: Command, delay: Duration) -> Option<i32> {
    let mut child = cmd
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let t0 = Instant::now();
    while t0.elapsed() < delay {
        if child.try_wait().unwrap().is_some() {
            break;
        }
        std::thread::sleep(Duration::from_micros(200));
    }
    let _ = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .stderr(Stdio::null())
        .status();
    child.wait().unwrap().code()
}

/// The delays: dense at the start (start-up and the path checks), then
/// spread over the run.
fn delays() -> Vec<Duration> {
    [0u64, 1, 2, 3, 5, 8, 12, 20, 35, 60, 100, 160, 250, 400]
        .iter()
        .map(|&m| Duration::from_millis(m))
        .collect()
}

#[test]
fn sigint_during_a_plot_only_write_leaves_no_temporary_file() {
    let mut codes = Vec::new();
    for (i, dt) in delays().into_iter().enumerate() {
        let d = tmp(&format!("plot-{i}"));
        let svg = d.join("landing.svg");
        let mut c = Command::new(env!("CARGO_BIN_EXE_elektrail"));
        c.args(["land", "--hs", "1.5", "--tp", "8", "--plot"])
            .arg(&svg);
        let code = interrupt_after(c, dt);
        assert!(
            partials(&d).is_empty(),
            "SIGINT after {dt:?} (exit {code:?}) left {:?}",
            partials(&d)
        );
        match code {
            // None: killed by the signal before the handler was installed
            Some(130) | None => assert!(!svg.exists(), "interrupted, yet {} exists", svg.display()),
            Some(0) | Some(1) => {
                let s = std::fs::read_to_string(&svg).unwrap();
                assert!(s.trim_end().ends_with("</svg>"), "a complete SVG");
            }
            other => panic!("exit {other:?} after SIGINT at {dt:?}"),
        }
        codes.push(code);
    }
    assert!(
        codes.contains(&Some(130)),
        "some runs were interrupted: {codes:?}"
    );
}

/// A command with three outputs is all or nothing: interrupted (exit 130)
/// none of them is in place, finished (0 or 1) all are, complete.
#[test]
fn sigint_during_a_three_output_landing_leaves_all_or_nothing() {
    let mut codes = Vec::new();
    for (i, dt) in delays().into_iter().enumerate() {
        let d = tmp(&format!("three-{i}"));
        let (svg, csv, rec) = (d.join("l.svg"), d.join("l.csv"), d.join("l.json"));
        let mut c = Command::new(env!("CARGO_BIN_EXE_elektrail"));
        c.args(["land", "--hs", "1.5", "--tp", "8", "--plot"])
            .arg(&svg)
            .arg("--out")
            .arg(&csv)
            .arg("--record")
            .arg(&rec);
        let code = interrupt_after(c, dt);
        assert!(
            partials(&d).is_empty(),
            "SIGINT after {dt:?} (exit {code:?}) left {:?}",
            partials(&d)
        );
        let present: Vec<bool> = [&svg, &csv, &rec].iter().map(|p| p.exists()).collect();
        match code {
            Some(130) | None => assert_eq!(present, [false; 3], "interrupted after {dt:?}"),
            Some(0) | Some(1) => {
                assert_eq!(present, [true; 3], "finished after {dt:?}");
                let s = std::fs::read_to_string(&svg).unwrap();
                assert!(s.trim_end().ends_with("</svg>"), "a complete SVG");
                let r: serde_json::Value =
                    serde_json::from_str(&std::fs::read_to_string(&rec).unwrap()).unwrap();
                assert!(r.get("result").is_some(), "a complete record");
            }
            other => panic!("exit {other:?} after SIGINT at {dt:?}"),
        }
        codes.push(code);
    }
    assert!(
        codes.contains(&Some(130)),
        "some runs were interrupted: {codes:?}"
    );
}

#[test]
fn sigint_during_a_campaign_leaves_no_temporary_file_and_nothing_complete() {
    let mut codes = Vec::new();
    for (i, dt) in delays().into_iter().enumerate() {
        let d = tmp(&format!("campaign-{i}"));
        let out = d.join("out");
        let mut c = Command::new(env!("CARGO_BIN_EXE_elektrail"));
        c.args(["campaign", TINY, "--quiet", "--threads", "2", "--out"])
            .arg(&out);
        let code = interrupt_after(c, dt);
        assert!(
            partials(&d).is_empty(),
            "SIGINT after {dt:?} (exit {code:?}) left {:?}",
            partials(&d)
        );
        match code {
            Some(130) | None => assert!(
                !out.join("manifest.json").exists(),
                "interrupted, yet the campaign looks complete"
            ),
            Some(0) => assert!(out.join("manifest.json").exists()),
            other => panic!("exit {other:?} after SIGINT at {dt:?}"),
        }
        codes.push(code);
    }
    assert!(
        codes.contains(&Some(130)),
        "some runs were interrupted: {codes:?}"
    );
}
