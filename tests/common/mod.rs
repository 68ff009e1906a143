//! Scratch directories for the CLI integration tests.
//!
//! One directory per test process and kind, `elektrail-tests-KIND-PID` under
//! the system temp dir. The first call in a process removes the directories
//! that test processes no longer running left behind (a run's files are kept
//! until the next run, for a look after a failure), so repeated runs do not
//! fill the disk (they did: ≈ 5 GB of replay records and traces after a day of
//! runs). Liveness is read from `/proc`; elsewhere nothing is removed.

#![allow(dead_code)] // each test crate uses what it needs

use std::path::{Path, PathBuf};
use std::sync::Once;

const PREFIX: &str = "elektrail-tests-";

/// The scratch directory of this test process for `kind` (created).
pub fn scratch_dir(kind: &str) -> PathBuf {
    static SWEEP: Once = Once::new();
    SWEEP.call_once(sweep_stale);
    let d = std::env::temp_dir().join(format!("{PREFIX}{kind}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Remove the scratch directories of test processes that have ended.
fn sweep_stale() {
    if !Path::new("/proc/self").exists() {
        return;
    }
    let Ok(entries) = std::fs::read_dir(std::env::temp_dir()) else {
        return;
    };
    for e in entries.flatten() {
        let name = e.file_name();
        let Some(name) = name.to_str() else { continue };
        let Some(rest) = name.strip_prefix(PREFIX) else {
            continue;
        };
        let Some(pid) = rest.rsplit('-').next().and_then(|p| p.parse::<u32>().ok()) else {
            continue;
        };
        if pid != std::process::id() && !Path::new("/proc").join(pid.to_string()).exists() {
            let _ = std::fs::remove_dir_all(e.path());
        }
    }
}
