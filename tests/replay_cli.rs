//! `elektrail land --inputs` / `elektrail launch --inputs` (issue 13 item 6):
//! a record's seed and inputs re-run give a byte-identical record (and the
//! same CSV trace), for the kinds of scenario the CLI can build; bad files
//! are named errors with exit code 2.

use std::path::{Path, PathBuf};
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_elektrail"))
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("elektrail-replay-cli-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

fn run(args: &[&str], rec: &Path, csv: &Path) -> std::process::Output {
    let out = bin()
        .args(args)
        .arg("--record")
        .arg(rec)
        .arg("--out")
        .arg(csv)
        .output()
        .unwrap();
    assert!(
        matches!(out.status.code(), Some(0 | 1)),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// Run `args` writing a record, replay the record, compare the bytes of the
/// records, the traces and the reports; returns the record.
fn replays_identically(name: &str, args: &[&str]) -> serde_json::Value {
    let cmd = args[0];
    let (rec, csv) = (tmp(&format!("{name}.json")), tmp(&format!("{name}.csv")));
    let (rec2, csv2) = (
        tmp(&format!("{name}.2.json")),
        tmp(&format!("{name}.2.csv")),
    );
    let a = run(args, &rec, &csv);
    let b = run(&[cmd, "--inputs", rec.to_str().unwrap()], &rec2, &csv2);
    let (ra, rb) = (std::fs::read(&rec).unwrap(), std::fs::read(&rec2).unwrap());
    assert!(ra == rb, "{name}: the replayed record differs");
    assert!(
        std::fs::read(&csv).unwrap() == std::fs::read(&csv2).unwrap(),
        "{name}: the replayed trace differs"
    );
    assert_eq!(a.status.code(), b.status.code(), "{name}");
    // the report names the output files; everything else is the same
    let report = |o: &std::process::Output| {
        String::from_utf8_lossy(&o.stdout)
            .lines()
            .filter(|l| !l.starts_with("wrote "))
            .collect::<Vec<_>>()
            .join("\n")
    };
    assert_eq!(report(&a), report(&b), "{name}");
    serde_json::from_slice(&ra).unwrap()
}

#[test]
fn calm_fixed_ground_landing_replays_byte_identically() {
    // fixed ground takes no --seed (the CLI's default seed, 11)
    let r = replays_identically("calm", &["land"]);
    assert!(r["inputs"]["sea"].is_null());
}

#[test]
fn barge_bem_hs2_replays_byte_identically() {
    let r = replays_identically(
        "barge",
        &[
            "land",
            "--hs",
            "2",
            "--tp",
            "8",
            "--platform",
            "barge",
            "--seed",
            "7",
        ],
    );
    assert!(r["inputs"]["sea"]["response"]["Table"].is_object());
    assert_eq!(r["seed"], 7);
}

#[test]
fn semisub_wind_turbulence_spreading_replays_byte_identically() {
    let r = replays_identically(
        "semisub",
        &[
            "land",
            "--hs",
            "2.5",
            "--tp",
            "9",
            "--platform",
            "semisub",
            "--headwind",
            "8",
            "--wind-from",
            "20",
            "--turbulence",
            "--spreading",
            "10",
            "--wave-heading",
            "30",
            "--seed",
            "11",
        ],
    );
    assert!(r["inputs"]["wind"]["turbulence"].is_object());
    assert_eq!(r["inputs"]["sea"]["sea"]["spreading"]["s"], 10.0);
}

#[test]
fn gust_from_a_bare_inputs_file_and_its_record_replay() {
    // a gust has no CLI flag: a bare inputs object with --seed sets it
    let inputs = tmp("gust-inputs.json");
    std::fs::write(
        &inputs,
        r#"{"wind": {"speed_w20_m_s": 6.0, "turbulence": {}, "gust": {"amplitude_m_s": 3.0, "start_s": 6.0}},
            "sea": null, "tether": {"kind": "constant", "tension_n": 200.0}}"#,
    )
    .unwrap();
    let (rec, csv) = (tmp("gust.json"), tmp("gust.csv"));
    run(
        &["land", "--inputs", inputs.to_str().unwrap(), "--seed", "5"],
        &rec,
        &csv,
    );
    let r: serde_json::Value = serde_json::from_slice(&std::fs::read(&rec).unwrap()).unwrap();
    assert_eq!(r["seed"], 5);
    assert_eq!(r["inputs"]["wind"]["gust"]["amplitude_m_s"], 3.0);
    replays_identically("gust", &["land", "--inputs", rec.to_str().unwrap()]);
}

#[test]
fn constant_tether_replays_byte_identically() {
    let r = replays_identically(
        "tether",
        &[
            "land",
            "--hs",
            "1",
            "--tp",
            "7",
            "--tether-tension",
            "300",
            "--seed",
            "2",
        ],
    );
    assert_eq!(r["inputs"]["tether"]["kind"], "constant");
}

#[test]
fn failed_landing_replays_byte_identically() {
    // tolerances a tenth of the defaults: no capture, a wave-off
    let r = replays_identically(
        "failed",
        &[
            "land",
            "--hs",
            "3",
            "--tp",
            "8",
            "--platform",
            "barge",
            "--tol-scale",
            "0.1",
            "--seed",
            "4",
        ],
    );
    assert_eq!(r["result"], "failed");
    assert_eq!(r["wave_off"], true);
}

#[test]
fn rao_csv_platform_replays_byte_identically() {
    // a small table: heave and pitch at one heading (0.2 … 3 rad/s)
    let rao = tmp("rao.csv");
    let mut text = String::from("dof,omega_rad_s,heading_rad,amp,phase_rad\n");
    for k in 1..=15 {
        let w = 0.2 * k as f64;
        text += &format!("heave,{w},0,{},0\n", 1.0 / (1.0 + w * w));
        text += &format!("pitch,{w},0,{},1.5\n", 0.02 * w);
    }
    std::fs::write(&rao, text).unwrap();
    let r = replays_identically(
        "rao",
        &[
            "land",
            "--hs",
            "1.5",
            "--tp",
            "8",
            "--rao-csv",
            rao.to_str().unwrap(),
            "--seed",
            "8",
        ],
    );
    assert!(r["inputs"]["sea"]["response"]["Table"].is_object());
}

#[test]
fn take_off_replays_byte_identically() {
    let r = replays_identically(
        "launch",
        &[
            "launch",
            "--hs",
            "2",
            "--tp",
            "8",
            "--headwind",
            "5",
            "--turbulence",
            "--seed",
            "6",
        ],
    );
    assert!(r["release_airspeed_m_s"].is_number());
}

#[test]
fn stdin_and_seed_override() {
    let bare = tmp("bare.json");
    std::fs::write(
        &bare,
        r#"{"wind": {"speed_w20_m_s": 5.0, "turbulence": {}}}"#,
    )
    .unwrap();
    let b = bare.to_str().unwrap();
    let (rec7, rec8) = (tmp("bare7.json"), tmp("bare8.json"));
    run(
        &["land", "--inputs", b, "--seed", "7"],
        &rec7,
        &tmp("bare7.csv"),
    );
    run(
        &["land", "--inputs", b, "--seed", "8"],
        &rec8,
        &tmp("bare8.csv"),
    );
    assert!(std::fs::read(&rec7).unwrap() != std::fs::read(&rec8).unwrap());
    // `-` = stdin, and --seed overrides the record's: seed 7's record run
    // with --seed 8 is seed 8's record
    let as8 = tmp("bare7as8.json");
    let out = bin()
        .args(["land", "--inputs", "-", "--seed", "8", "--record"])
        .arg(&as8)
        .stdin(std::fs::File::open(&rec7).unwrap())
        .output()
        .unwrap();
    assert!(matches!(out.status.code(), Some(0 | 1)), "{out:?}");
    assert!(std::fs::read(&as8).unwrap() == std::fs::read(&rec8).unwrap());
}

fn usage_error(args: &[&str], stdin: &str) -> String {
    use std::io::Write;
    let mut c = bin()
        .args(args)
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    c.stdin.take().unwrap().write_all(stdin.as_bytes()).unwrap();
    let out = c.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(2), "{args:?} {stdin}: {err}");
    err
}

#[test]
fn bad_files_are_named_errors() {
    // scenario flags with --inputs: clap conflicts
    let e = usage_error(&["land", "--inputs", "-", "--hs", "2"], "{}");
    assert!(e.contains("--inputs") && e.contains("--hs"), "{e}");
    let e = usage_error(&["launch", "--inputs", "-", "--climb", "3"], "{}");
    assert!(e.contains("--climb"), "{e}");
    // a bare object needs --seed
    let e = usage_error(&["land", "--inputs", "-"], "{}");
    assert!(e.contains("--seed"), "{e}");
    // a missing file names it
    let e = usage_error(&["land", "--inputs", "/nonexistent/r.json"], "");
    assert!(e.contains("/nonexistent/r.json"), "{e}");
    // Hs < 0: the spectrum's constructor, with the field path
    let sea = r#"{"seed": 1, "inputs": {"sea": {"sea": {"spectrum": {"Jonswap": {"hs": -2.0, "tp": 8.0, "gamma": 2.0}}, "mean_direction_rad": 0.0, "spreading": null},
        "synthesis": {"n_components": 200, "seed": 0, "frequency_mode": "RandomWithinBin", "random_amplitudes": false, "omega_range": null, "anchor_interval": 256, "bin_mix": 0.5, "jitter": 0.5},
        "response": {"Parametric": {"surge": null, "sway": null, "heave": null, "roll": null, "pitch": null}},
        "platform_heading_rad": 0.0, "rail": {"x_m": 0.0, "y_m": 0.0, "z_m": 10.0, "axis_heading_rad": 0.0}}}}"#;
    let e = usage_error(&["land", "--inputs", "-"], sea);
    assert!(
        e.contains("--inputs stdin: inputs.sea.sea.spectrum.Jonswap") && e.contains("hs > 0"),
        "{e}"
    );
    // the same sea is fine with a positive Hs
    let ok = sea.replace("-2.0", "1.0");
    let out = {
        use std::io::Write;
        let mut c = bin()
            .args(["land", "--inputs", "-"])
            .stdin(std::process::Stdio::piped())
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        c.stdin.take().unwrap().write_all(ok.as_bytes()).unwrap();
        c.wait_with_output().unwrap()
    };
    assert!(matches!(out.status.code(), Some(0 | 1)), "{out:?}");
    // an unknown field
    let e = usage_error(
        &["land", "--inputs", "-", "--seed", "1"],
        r#"{"tolerance": {}}"#,
    );
    assert!(e.contains("tolerance"), "{e}");
    // a breaking sea: the validity rule of every sea option
    let steep = sea
        .replace("-2.0", "9.0")
        .replace("\"tp\": 8.0", "\"tp\": 5.0");
    let e = usage_error(&["land", "--inputs", "-"], &steep);
    assert!(e.contains("steepness"), "{e}");
    // a take-off record given to land
    let e = usage_error(
        &["land", "--inputs", "-"],
        r#"{"release_airspeed_m_s": 25.0, "seed": 1, "inputs": {}}"#,
    );
    assert!(e.contains("elektrail launch --inputs"), "{e}");
}
