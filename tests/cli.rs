//! The `elektrail` binary as a user meets it: JSON schema of `paper --json`,
//! CSV from `simulate`, plots, and clear errors for bad input.

mod common;

use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_elektrail"))
}

#[test]
fn paper_json_follows_the_schema() {
    let out = bin().args(["paper", "--json"]).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for k in [
        "landing_acceleration",
        "landing_deceleration",
        "takeoff_acceleration",
        "takeoff_deceleration",
    ] {
        let p = &v["phases"][k];
        for f in [
            "distance_m",
            "delta_v_m_s",
            "peak_accel_m_s2",
            "duration_s",
            "cord_strain_start",
            "cord_strain_end",
        ] {
            assert!(p[f].is_number(), "phases.{k}.{f} missing");
        }
    }
    assert!(
        v["phases"]["landing_deceleration"]["peak_accel_m_s2"]
            .as_f64()
            .unwrap()
            < 0.0,
        "decelerations are negative"
    );
    for f in [
        "bls_acceleration_m",
        "bls_deceleration_m",
        "landing_m",
        "takeoff_m",
        "system_m",
    ] {
        assert!(v["lengths"][f].is_number(), "lengths.{f}");
    }
    let rows = v["sync_sensitivity"].as_array().unwrap();
    assert_eq!(rows.len(), 4);
    for r in rows {
        for f in ["t_sync_s", "system_m", "takeoff_sync_available_s"] {
            assert!(r[f].is_number());
        }
    }
    assert!(v["lmd"]["takeoff_m"].is_number() && v["lmd"]["landing_m"].is_number());
}

#[test]
fn paper_table_shows_both_values_and_explains() {
    let out = bin().args(["paper"]).output().unwrap();
    let s = String::from_utf8_lossy(&out.stdout);
    assert!(s.contains("DIFFERS") && s.contains("confirmed"));
    assert!(s.contains("Why numbers differ"));
}

#[test]
fn simulate_writes_csv_and_plot() {
    let dir = common::scratch_dir("cli");
    let csv = dir.join("run.csv");
    let svg = dir.join("run.svg");
    let out = bin()
        .args(["simulate", "--phase", "landing-deceleration", "--out"])
        .arg(&csv)
        .arg("--plot")
        .arg(&svg)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut rd = csv::Reader::from_path(&csv).unwrap();
    let h = rd.headers().unwrap().clone();
    for c in [
        "t_s",
        "x_m",
        "v_m_s",
        "a_m_s2",
        "x_bl_m",
        "cord_strain",
        "f_e_n",
        "f_mu_n",
        "f_motor_n",
    ] {
        assert!(h.iter().any(|x| x == c), "column {c}");
    }
    let rows: Vec<_> = rd.records().map(|r| r.unwrap()).collect();
    assert!(rows.len() > 100);
    let v_last: f64 = rows.last().unwrap()[3].parse().unwrap();
    assert_eq!(v_last, 0.0, "ends at rest");
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_params_file_is_rejected_with_field_and_range() {
    let dir = common::scratch_dir("cli-bad");
    let f = dir.join("bad.toml");
    std::fs::write(&f, "m_bt = -3.0\n").unwrap();
    let out = bin()
        .args(["simulate", "--phase", "takeoff-acceleration", "--params"])
        .arg(&f)
        .output()
        .unwrap();
    assert!(!out.status.success());
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(e.contains("m_bt") && e.contains("allowed"), "{e}");
    let out = bin()
        .args(["simulate", "--phase", "sideways"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let out = bin()
        .args([
            "simulate",
            "--phase",
            "landing-acceleration",
            "--plot",
            "x.gif",
        ])
        .output()
        .unwrap();
    assert!(String::from_utf8_lossy(&out.stderr).contains(".svg or .png"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn whole_run_on_fixed_ground_and_on_a_moving_deck() {
    let dir = common::scratch_dir("cli-run");
    let csv = dir.join("run.csv");
    let fixed = bin()
        .args(["run", "--operation", "landing", "--out"])
        .arg(&csv)
        .output()
        .unwrap();
    assert!(
        fixed.status.success(),
        "{}",
        String::from_utf8_lossy(&fixed.stderr)
    );
    let s = String::from_utf8_lossy(&fixed.stdout);
    assert!(
        s.contains("stopped") && s.contains("synchronisation") && s.contains("captured"),
        "{s}"
    );
    let last_x = |path: &std::path::Path| -> f64 {
        let mut rd = csv::Reader::from_path(path).unwrap();
        let rows: Vec<_> = rd.records().map(|r| r.unwrap()).collect();
        assert_eq!(&rows.last().unwrap()[5], "6", "ends in phase 6 (stopped)");
        rows.last().unwrap()[1].parse().unwrap()
    };
    let x_fixed = last_x(&csv);
    let wavy = bin()
        .args([
            "run",
            "--operation",
            "landing",
            "--hs",
            "2.5",
            "--tp",
            "12",
            "--platform",
            "barge",
            "--out",
        ])
        .arg(&csv)
        .output()
        .unwrap();
    assert!(
        wavy.status.success(),
        "{}",
        String::from_utf8_lossy(&wavy.stderr)
    );
    let x_wavy = last_x(&csv);
    assert!(
        (x_wavy - x_fixed).abs() > 1e-3,
        "a pitching barge changes the stop: {x_fixed} vs {x_wavy}"
    );
    assert!((x_wavy - x_fixed).abs() < 2.0);
    let bad = bin().args(["run", "--dt", "1"]).output().unwrap();
    assert!(!bad.status.success() && String::from_utf8_lossy(&bad.stderr).contains("--dt"));
    let bad = bin().args(["run", "--hs", "2.5"]).output().unwrap();
    assert!(!bad.status.success(), "--hs needs --tp");
    std::fs::remove_dir_all(&dir).ok();
}

// ---- issue 8: verdicts, exit codes, output files, options, params ----

fn tmpdir(name: &str) -> std::path::PathBuf {
    let d = common::scratch_dir("cli8").join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run_cli(args: &[&str]) -> (i32, String, String) {
    let o = bin().args(args).output().unwrap();
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

fn partials(d: &std::path::Path) -> Vec<String> {
    std::fs::read_dir(d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains("partial"))
        .collect()
}

#[test]
fn run_verdicts_name_what_failed_and_exit_non_zero() {
    let (c, s, _) = run_cli(&["run"]);
    assert_eq!(c, 0, "{s}");
    assert!(s.contains("verdict: landing: captured at t = "), "{s}");
    assert!(
        s.contains("x_br,i = 17.631 m (default"),
        "the trolley position in use: {s}"
    );
    // trolley reached during the BLLS acceleration: not captured
    let (c, s, _) = run_cli(&["run", "--x-br-i", "5"]);
    assert_eq!(c, 1, "{s}");
    assert!(
        s.contains("NOT CAPTURED") && s.contains("synchronisation never started"),
        "{s}"
    );
    assert!(!s.contains("within limits"));
    // trolley out of reach: the time cap
    let (c, s, _) = run_cli(&["run", "--x-br-i", "1e6", "--t-max", "5"]);
    assert_eq!(c, 1, "{s}");
    assert!(
        s.contains("not finished") && s.contains("t_max = 5 s"),
        "{s}"
    );
    // take-off with the paper's parameters: which limit, when, by how much
    let (c, s, _) = run_cli(&["run", "--operation", "takeoff"]);
    assert_eq!(c, 1, "{s}");
    assert!(
        s.contains("acceleration limit EXCEEDED")
            && s.contains("5 g limit 49.05 m/s2")
            && s.contains("blls_acceleration")
            && s.contains("t ∈ [0.000, 0.010] s"),
        "{s}"
    );
    let by: f64 = s.split(" by ").nth(1).unwrap()[..4].trim().parse().unwrap();
    assert!(by > 0.5 && by < 1.5, "over by {by} m/s2");
    // JSON summary
    let (c, j, _) = run_cli(&["run", "--x-br-i", "5", "--json"]);
    assert_eq!(c, 1);
    let v: serde_json::Value = serde_json::from_str(&j).unwrap();
    assert_eq!(v["command"], "run");
    assert_eq!(v["verdict"]["ok"], false);
    assert_eq!(v["verdict"]["exit_code"], 1);
    assert_eq!(v["captured"], false);
    assert_eq!(v["final_phase"], "stopped");
    // the cap, the sign of the wind and the default trolley position are in --help
    let (_, h, _) = run_cli(&["run", "--help"]);
    for want in [
        "120",
        "negative = tailwind",
        "17.63",
        "Exit codes",
        "--wave-heading",
    ] {
        assert!(h.contains(want), "run --help lacks `{want}`");
    }
    let x = elektrail_model::run::default_x_br_i(&elektrail_model::Parameters::default()).unwrap();
    assert!(
        h.contains(&format!("{x:.2} m")),
        "help shows the default x_br,i {x:.2}"
    );
}

#[test]
fn negative_numbers_parse_and_are_range_checked() {
    let (c, s, e) = run_cli(&["run", "--headwind", "-30"]);
    assert_eq!(c, 0, "{e}");
    let (_, s0, _) = run_cli(&["run"]);
    assert_ne!(s, s0, "a tailwind changes the run");
    let (c, _, e) = run_cli(&["run", "--headwind", "-60"]);
    assert_eq!(c, 2);
    assert!(
        e.contains("--headwind -60") && e.contains("[-50, 50]"),
        "{e}"
    );
    let (c, _, e) = run_cli(&["run", "--t-release", "-1"]);
    assert_eq!(c, 2);
    assert!(e.contains("--t-release -1") && e.contains(">= 0"), "{e}");
    let (c, _, e) = run_cli(&["run", "--x-br-i", "-3"]);
    assert_eq!(c, 2);
    assert!(e.contains("--x-br-i"), "{e}");
}

#[test]
fn sea_options_are_shared_and_never_silently_ignored() {
    let (c, _, e) = run_cli(&["run", "--platform", "barge", "--seed", "3"]);
    assert_eq!(c, 2);
    assert!(
        e.contains("--platform, --seed given without a sea state") && e.contains("--hs"),
        "{e}"
    );
    // run takes every option waves takes, with the same defaults
    let (c, j, e) = run_cli(&[
        "run",
        "--hs",
        "2.5",
        "--tp",
        "8",
        "--platform",
        "barge",
        "--wave-heading",
        "90",
        "--gamma",
        "2",
        "--spreading",
        "10",
        "--rail-y",
        "5",
        "--rail-heading",
        "10",
        "--json",
    ]);
    assert!(c == 0 || c == 1, "{e}");
    let v: serde_json::Value = serde_json::from_str(&j).unwrap();
    assert_eq!(v["sea"]["wave_heading_deg"], 90.0);
    assert_eq!(v["sea"]["rail_m"], serde_json::json!([20.0, 5.0, 15.0]));
    let (_, jr, _) = run_cli(&["run", "--hs", "2.5", "--tp", "8", "--json"]);
    let d = tmpdir("seadefaults");
    let (_, jw, _) = run_cli(&[
        "waves",
        "--hs",
        "2.5",
        "--tp",
        "8",
        "--duration",
        "10",
        "--json",
        "--out",
        d.join("w.csv").to_str().unwrap(),
    ]);
    let (r, w): (serde_json::Value, serde_json::Value) = (
        serde_json::from_str(&jr).unwrap(),
        serde_json::from_str(&jw).unwrap(),
    );
    for k in [
        "platform",
        "seed",
        "rail_m",
        "wave_heading_deg",
        "rail_heading_deg",
    ] {
        assert_eq!(
            r["sea"][k], w["sea"][k],
            "default {k} differs between run and waves"
        );
    }
    assert_eq!(r["sea"]["seed"], 11);
    // an impossible sea is rejected by both, naming the limit
    for cmd in [
        vec!["run", "--hs", "250", "--tp", "12", "--platform", "barge"],
        vec!["waves", "--hs", "250", "--tp", "12", "--out", "/dev/null"],
    ] {
        let (c, _, e) = run_cli(&cmd);
        assert_eq!(c, 2, "{cmd:?}");
        assert!(e.contains("steepness") && e.contains("1/7"), "{e}");
    }
    // a steep but possible sea warns with DNV-RP-C205's limit
    let (c, _, e) = run_cli(&["run", "--hs", "8", "--tp", "8"]);
    assert!(c == 0 || c == 1);
    assert!(
        e.contains("warning") && e.contains("DNV-RP-C205") && e.contains("1/15"),
        "{e}"
    );
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn outputs_dash_is_stdout_special_files_in_place_symlinks_followed() {
    let d = tmpdir("out");
    // `-` = stdout (CSV), the report goes to stderr, no file named `-`
    let o = bin()
        .current_dir(&d)
        .args(["simulate", "--phase", "landing-deceleration", "--out", "-"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0));
    let s = String::from_utf8_lossy(&o.stdout);
    assert!(s.starts_with("segment,t_s,"), "{}", &s[..80.min(s.len())]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("verdict:"));
    assert!(!d.join("-").exists(), "no file named -");
    // two outputs on stdout is a usage error
    let (c, _, e) = run_cli(&["run", "--out", "-", "--json"]);
    assert_eq!(c, 2);
    assert!(e.contains("stdout is already used"), "{e}");
    // /dev/null is written in place (stays a device, even as root)
    let (c, _, e) = run_cli(&["run", "--out", "/dev/null"]);
    assert_eq!(c, 0, "{e}");
    use std::os::unix::fs::FileTypeExt;
    assert!(std::fs::metadata("/dev/null")
        .unwrap()
        .file_type()
        .is_char_device());
    // /dev/full: an I/O error (exit 3) naming --out; the device is untouched
    if std::path::Path::new("/dev/full").exists() {
        let (c, _, e) = run_cli(&["waves", "--hs", "2.5", "--tp", "8", "--out", "/dev/full"]);
        assert_eq!(c, 3, "{e}");
        assert!(e.contains("--out /dev/full"), "{e}");
        assert!(std::fs::metadata("/dev/full")
            .unwrap()
            .file_type()
            .is_char_device());
    }
    // a symlink is written through; the link stays
    let real = d.join("real.csv");
    let link = d.join("link.csv");
    std::fs::write(&real, "old").unwrap();
    std::os::unix::fs::symlink(&real, &link).unwrap();
    let (c, _, e) = run_cli(&["run", "--out", link.to_str().unwrap()]);
    assert_eq!(c, 0, "{e}");
    assert!(std::fs::symlink_metadata(&link)
        .unwrap()
        .file_type()
        .is_symlink());
    assert!(std::fs::read_to_string(&real).unwrap().starts_with("t_s,"));
    assert!(partials(&d).is_empty());
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn paths_and_extensions_are_checked_before_computing() {
    let d = tmpdir("paths");
    let csv = d.join("deck.csv");
    let (c, _, e) = run_cli(&[
        "waves",
        "--hs",
        "2.5",
        "--tp",
        "8",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        d.join("plot.pdf").to_str().unwrap(),
    ]);
    assert_eq!(c, 2);
    assert!(e.contains("--plot") && e.contains(".svg or .png"), "{e}");
    assert!(
        !csv.exists(),
        "nothing computed or written before the plot path check"
    );
    let (c, _, e) = run_cli(&["run", "--plot", "/nonexistent/dir/p.svg"]);
    assert_eq!(c, 2);
    assert!(
        e.contains("--plot") && e.contains("/nonexistent/dir") && !e.contains("ImageError"),
        "{e}"
    );
    let (c, _, e) = run_cli(&[
        "simulate",
        "--phase",
        "landing-acceleration",
        "--out",
        "x.txt",
    ]);
    assert_eq!(c, 2);
    assert!(e.contains("--out") && e.contains(".csv"), "{e}");
    // a run that fails after the check leaves an existing file as it was
    std::fs::write(&csv, "keep me").unwrap();
    let (c, _, _) = run_cli(&[
        "waves",
        "--hs",
        "2.5",
        "--tp",
        "8",
        "--dt",
        "2",
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(c, 2);
    assert_eq!(std::fs::read_to_string(&csv).unwrap(), "keep me");
    assert!(partials(&d).is_empty());
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn closed_stdout_neither_panics_nor_loses_the_csv() {
    let d = tmpdir("pipe");
    let csv = d.join("run.csv");
    let mut child = bin()
        .args(["simulate", "--phase", "landing-deceleration", "--out"])
        .arg(&csv)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take()); // like `| head -0`: every report line meets EPIPE
    let out = child.wait_with_output().unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.lines().count() > 100 && text.ends_with('\n'));
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn sigint_leaves_no_partial_output() {
    let d = tmpdir("sigint");
    let csv = d.join("big.csv");
    let child = bin()
        .args([
            "waves",
            "--hs",
            "2.5",
            "--tp",
            "8",
            "--duration",
            "1e6",
            "--components",
            "50",
            "--out",
        ])
        .arg(&csv)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // wait until the temporary file is being written
    let t0 = std::time::Instant::now();
    while partials(&d).is_empty() && t0.elapsed().as_secs() < 20 {
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    assert!(!partials(&d).is_empty(), "streaming into a temporary file");
    std::thread::sleep(std::time::Duration::from_millis(300));
    let st = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(st.success());
    let out = child.wait_with_output().unwrap();
    assert_eq!(
        out.status.code(),
        Some(130),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(!csv.exists(), "no truncated CSV under the target name");
    assert!(
        partials(&d).is_empty(),
        "temporary file removed: {:?}",
        partials(&d)
    );
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn params_lists_every_parameter_and_hints_fmu_names() {
    let (c, s, _) = run_cli(&["params"]);
    assert_eq!(c, 0);
    for want in [
        "TOML name",
        "FMU name",
        "f_m",
        "F_m",
        "4000.0",
        "Table 4",
        "bls_dec.n_e",
        "an integer in [1, 1000]",
    ] {
        assert!(s.contains(want), "params lacks `{want}`");
    }
    let (_, j, _) = run_cli(&["params", "--json"]);
    let v: serde_json::Value = serde_json::from_str(&j).unwrap();
    let list = v["parameters"].as_array().unwrap();
    assert!(list.len() >= 28);
    for p in list {
        for k in ["toml", "fmu", "default", "unit", "allowed"] {
            assert!(p[k].is_string(), "{p} lacks {k}");
        }
    }
    let d = tmpdir("params");
    let f = d.join("p.toml");
    std::fs::write(&f, "F_m = 3000.0\n").unwrap();
    let (c, _, e) = run_cli(&["run", "--params", f.to_str().unwrap()]);
    assert_eq!(c, 2);
    assert!(
        e.contains("unknown field `F_m`") && e.contains("did you mean `f_m`"),
        "{e}"
    );
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn run_csv_names_phases_and_plot_marks_limits_and_events() {
    let d = tmpdir("runplot");
    let csv = d.join("run.csv");
    let svg = d.join("run.svg");
    let (c, _, e) = run_cli(&[
        "run",
        "--hs",
        "2.5",
        "--tp",
        "12",
        "--platform",
        "barge",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(c, 0, "{e}");
    let mut rd = csv::Reader::from_path(&csv).unwrap();
    let h = rd.headers().unwrap().clone();
    let ip = h.iter().position(|x| x == "phase").unwrap();
    assert_eq!(&h[ip + 1], "phase_name");
    let names: std::collections::BTreeSet<String> = rd
        .records()
        .map(|r| r.unwrap()[ip + 1].to_string())
        .collect();
    for n in [
        "blls_acceleration",
        "synchronisation",
        "cruise",
        "blls_deceleration",
        "stopped",
    ] {
        assert!(names.contains(n), "{names:?}");
    }
    let s = std::fs::read_to_string(&svg).unwrap();
    for want in [
        "barge, Hs 2.5 m, Tp 12 s",
        "seed 11",
        "5 g",
        "10 g",
        "synchronisation",
        "capture",
        "deck.accel_along",
        "trolley x_br,i",
    ] {
        assert!(s.contains(want), "run plot lacks `{want}`");
    }
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn every_command_has_a_json_summary_with_the_verdict() {
    let d = tmpdir("json");
    let w = d.join("w.csv");
    let c_out = d.join("campaign");
    let tiny = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/campaign_tiny.toml");
    for args in [
        vec![
            "campaign",
            tiny,
            "--quiet",
            "--json",
            "--out",
            c_out.to_str().unwrap(),
        ],
        vec!["paper", "--json"],
        vec!["params", "--json"],
        vec!["simulate", "--phase", "landing-deceleration", "--json"],
        vec!["run", "--json"],
        vec![
            "waves",
            "--hs",
            "2",
            "--tp",
            "9",
            "--duration",
            "60",
            "--json",
            "--out",
            w.to_str().unwrap(),
        ],
    ] {
        let (c, j, e) = run_cli(&args);
        assert_eq!(c, 0, "{args:?}: {e}");
        let v: serde_json::Value =
            serde_json::from_str(&j).unwrap_or_else(|x| panic!("{args:?}: {x}: {j}"));
        assert_eq!(v["command"], args[0]);
        assert_eq!(v["verdict"]["ok"], true);
        assert_eq!(v["verdict"]["exit_code"], 0);
        assert!(v["verdict"]["text"].is_string());
    }
    let (c, j, _) = run_cli(&["simulate", "--phase", "takeoff-acceleration", "--json"]);
    assert_eq!(c, 1, "5 g exceeded: failed");
    let v: serde_json::Value = serde_json::from_str(&j).unwrap();
    assert!(v["exceedance"]["over_by_m_s2"].as_f64().unwrap() > 0.0);
    let (_, h, _) = run_cli(&["simulate", "--help"]);
    assert!(h.contains("[default: 1e-10]"), "--tol default readable");
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn paper_table_columns_stay_aligned() {
    let (c, s, _) = run_cli(&["paper"]);
    assert_eq!(c, 0);
    let header = s.lines().find(|l| l.starts_with("source ")).unwrap();
    let col = header.find("verdict").unwrap();
    let mut rows = 0;
    for l in s
        .lines()
        .filter(|l| l.ends_with("confirmed") || l.ends_with("DIFFERS"))
    {
        let at = l.chars().count() - l.split_whitespace().last().unwrap().chars().count();
        assert_eq!(at, header[..col].chars().count(), "misaligned row: {l}");
        rows += 1;
    }
    assert!(rows > 30);
    assert!(s.contains("Eqs. 23, 27-30"));
}

/// The figures wave-motion/README.md quotes are what the example prints now.
#[test]
fn docs_figures_match_what_the_examples_print() {
    let require = std::env::var("ELEKTRAIL_REQUIRE_FMPY").is_ok_and(|v| v == "1");
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let fmus = root.join("target/fmu");
    let python = std::env::var("ELEKTRAIL_PYTHON").ok();
    let ready = python.is_some()
        && fmus.join("ElektRail.fmu").exists()
        && fmus.join("PlatformMotion.fmu").exists();
    if !ready {
        assert!(
            !require,
            "ELEKTRAIL_REQUIRE_FMPY=1 but ELEKTRAIL_PYTHON or target/fmu/*.fmu missing"
        );
        eprintln!("skipped: set ELEKTRAIL_PYTHON and run package-fmu");
        return;
    }
    let d = tmpdir("docs");
    let o = Command::new(python.unwrap())
        .current_dir(&d)
        .arg(root.join("examples/coupled_landing.py"))
        .args(["--fmu-dir", fmus.to_str().unwrap(), "--plot"])
        .output()
        .unwrap();
    let s = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{s}{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(
        d.join("coupled_landing.png").exists(),
        "--plot without a name works as the README shows"
    );
    let num = |after: &str, end: &str| -> f64 {
        s.split(after)
            .nth(1)
            .unwrap()
            .split(end)
            .next()
            .unwrap()
            .trim()
            .parse()
            .unwrap()
    };
    let x_moving = num("stopped on the moving deck at t = 1.50 s, x = ", " m");
    let x_fixed = num("fixed ground: t = 1.50 s, x = ", " m");
    let dv = num("max |carriage.v(moving) - carriage.v(fixed)| = ", " m/s");
    let pitch = s
        .split("max |deck.pitch| = ")
        .nth(1)
        .unwrap()
        .split(' ')
        .next()
        .unwrap()
        .to_string();
    let readme = std::fs::read_to_string(root.join("wave-motion/README.md")).unwrap();
    for want in [
        format!(
            "({x_moving:.4} m vs {x_fixed:.4} m; max speed\ndifference {:.1} mm/s)",
            1e3 * dv
        ),
        format!("{:+.1} mm beyond", 1e3 * (x_moving - x_fixed)),
        format!("max |deck.pitch| {pitch} rad"),
    ] {
        assert!(
            readme.contains(&want),
            "wave-motion/README.md should say `{want}`"
        );
    }
    std::fs::remove_dir_all(&d).ok();
}
