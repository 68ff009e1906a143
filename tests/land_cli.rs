//! `elektrail land` / `elektrail launch` as a user meets them: the summary's
//! first line, exit codes, CSV columns with units, the record, named errors.

mod common;

use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_elektrail"))
}

/// A landing in Hs 1 m, Tp 8 s (the platform and the rest follow).
const LAND_HS1: [&str; 5] = ["land", "--hs", "1", "--tp", "8"];
/// The landing both record tests run: semisub, 8 m/s headwind, seed 7.
const SEMISUB_WIND_SEED7: [&str; 6] = ["--platform", "semisub", "--headwind", "8", "--seed", "7"];

fn tmp(name: &str) -> std::path::PathBuf {
    common::scratch_dir("land-cli").join(name)
}

#[test]
fn land_success_summary_csv_record_plot() {
    let (csv, rec, svg) = (tmp("a.csv"), tmp("a.json"), tmp("a.svg"));
    let out = bin()
        .args(LAND_HS1)
        .args(SEMISUB_WIND_SEED7)
        .arg("--out")
        .arg(&csv)
        .arg("--record")
        .arg(&rec)
        .arg("--plot")
        .arg(&svg)
        .output()
        .unwrap();
    // the report is on stdout (stderr when stdout carries data)
    let err = String::from_utf8_lossy(&out.stdout);
    let first = err.lines().next().unwrap_or("");
    assert!(
        first == "result: success" || first.starts_with("result: failed ("),
        "{err}"
    );
    assert_eq!(
        out.status.code(),
        Some(if first == "result: success" { 0 } else { 1 }),
        "{err}"
    );
    assert!(
        err.contains("margins") && err.contains("sink_rate_m_s"),
        "{err}"
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let header = text.lines().next().unwrap();
    for c in [
        "t_s",
        "uav_x_m",
        "uav_y_m",
        "uav_z_m",
        "uav_vx_m_s",
        "uav_vz_m_s",
        "carriage_x_m",
        "carriage_v_m_s",
        "interface_z_m",
        "interface_vz_m_s",
        "deck_pitch_rad",
        "phase",
    ] {
        assert!(
            header.split(',').any(|h| h == c),
            "column {c} missing: {header}"
        );
    }
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&rec).unwrap()).unwrap();
    for f in [
        "result",
        "first_failed",
        "margins",
        "at_capture",
        "capture_time_s",
        "window_s",
        "peak_uav_accel_m_s2",
        "peak_carriage_accel_m_s2",
        "stop_x_m",
        "rail_length_m",
        "hold_down_n",
        "seed",
        "inputs",
    ] {
        assert!(r.get(f).is_some(), "record field {f} missing");
    }
    assert_eq!(r["seed"], 7);
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    // same seed: the same record, byte for byte
    let rec2 = tmp("b.json");
    let out2 = bin()
        .args(LAND_HS1)
        .args(SEMISUB_WIND_SEED7)
        .arg("--record")
        .arg(&rec2)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), out2.status.code());
    assert_eq!(std::fs::read(&rec).unwrap(), std::fs::read(&rec2).unwrap());
}

#[test]
fn land_failure_exits_1_naming_the_criterion() {
    let out = bin()
        .args(LAND_HS1)
        .args(["--platform", "barge", "--tol-scale", "0.01", "--seed", "3"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.lines().next().unwrap().starts_with("result: failed ("),
        "{err}"
    );
    assert!(err.contains("WAVE-OFF"), "{err}");
    assert!(err.contains("actuators frozen"), "{err}");
}

#[test]
fn launch_reports_the_take_off() {
    let out = bin().args(["launch", "--json"]).output().unwrap();
    // the paper's take-off peaks at 5.10 g: the 5 g limit fails
    assert_eq!(out.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["record"]["first_failed"], "uav_accel_m_s2");
    assert!(v["record"]["release_airspeed_m_s"].as_f64().unwrap() > 24.9);
}

#[test]
fn bad_input_is_named() {
    for (args, needle) in [
        (vec!["land", "--hs", "-1", "--tp", "8"], "hs"),
        (
            vec!["land", "--hs", "2", "--tp", "8", "--platform", "raft"],
            "platform",
        ),
        (vec!["land", "--tol-scale", "0"], "--tol-scale"),
        (vec!["land", "--headwind", "nan"], "wind"),
        (
            vec!["land", "--approach-distance", "-5"],
            "approach.distance_m",
        ),
        (vec!["launch", "--climb", "0"], "climb_s"),
    ] {
        let out = bin().args(&args).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

/// Issue 13 leftovers (fix, item 4): the CLI's own range messages show a
/// number by `elektrail_model::number::Shown` — ±1e-300 in exponent form,
/// not as a 302-character decimal.
#[test]
fn cli_range_errors_show_tiny_values_in_exponent_form() {
    for (args, needle) in [
        (vec!["land", "--tol-scale=-1e-300"], "--tol-scale -1e-300: "),
        (vec!["run", "--dt", "1e-300"], "--dt 1e-300: "),
        (vec!["run", "--t-max=-1e-300"], "--t-max -1e-300: "),
        (vec!["run", "--t-release=-1e-300"], "--t-release -1e-300: "),
        (
            vec![
                "simulate",
                "--phase",
                "landing-acceleration",
                "--max-step=-1e-300",
            ],
            "--max-step -1e-300: ",
        ),
        (
            vec![
                "land",
                "--hs",
                "2",
                "--tp",
                "8",
                "--viscous-damping",
                "0,0,-1e-300,0,0,0",
            ],
            "heave = -1e-300: ",
        ),
    ] {
        let out = bin().args(&args).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(!err.contains("00000000"), "{args:?}: {err}");
    }
}
