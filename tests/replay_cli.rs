//! `elektrail land --inputs` / `elektrail launch --inputs` (issue 13 item 6):
//! a record's seed and inputs re-run give a byte-identical record (and the
//! same CSV trace), for the kinds of scenario the CLI can build; bad files
//! are named errors with exit code 2.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_elektrail"))
}

fn tmp(name: &str) -> PathBuf {
    common::scratch_dir("replay-cli").join(name)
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
    std::fs::write(&rao, &text).unwrap();
    // (`replays_identically("rao", …)` writes its trace to rao.csv)
    let table = tmp("rao_table.csv");
    std::fs::write(&table, &text).unwrap();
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
    // the table ends at 3 rad/s and the waves reach above it: the direct run
    // warns, and now the replay too, with the same numbers (closing note 4:
    // a replayed table did not repeat the frequency-coverage warning)
    let direct = bin()
        .args(["land", "--hs", "1.5", "--tp", "8", "--rao-csv"])
        .arg(&table)
        .args(["--seed", "8"])
        .output()
        .unwrap();
    let replay = bin()
        .args(["land", "--inputs"])
        .arg(tmp("rao.json"))
        .output()
        .unwrap();
    let coverage = |o: &std::process::Output| {
        String::from_utf8_lossy(&o.stderr)
            .lines()
            .filter_map(|l| l.split_once(" ends at omega").map(|(_, b)| b.to_string()))
            .collect::<Vec<_>>()
    };
    assert_eq!(coverage(&direct).len(), 1, "{direct:?}");
    assert_eq!(coverage(&direct), coverage(&replay), "{replay:?}");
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
    // a command refused before it reads stdin closes the pipe: not an error here
    if let Err(e) = c.stdin.take().unwrap().write_all(stdin.as_bytes()) {
        assert_eq!(e.kind(), std::io::ErrorKind::BrokenPipe, "{e}");
    }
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
    // an endless file is refused at the size limit, not read forever
    let o = bin()
        .args(["land", "--inputs", "/dev/zero"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("MiB"));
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

/// Issue 13 item 6 / brief item 3: a row of a campaign's samples.csv replays
/// as a single landing: `elektrail campaign SCENARIO --sample-inputs INDEX`
/// writes the sample's seed and inputs, `elektrail land --inputs` runs them,
/// and the record's result, first_failed and margins are the row's, bit for
/// bit (and stop_x_m, window_s, rail length, peaks, hold-down).
#[test]
fn campaign_rows_replay_as_single_landings() {
    // barge, tight tolerances: rows that fail on dz_m, sink_rate_m_s,
    // dpitch_rad and rows that succeed
    let tiny = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/campaign_mixed.toml"
    );
    let dir = tmp("campaign");
    let o = bin()
        .args(["campaign", tiny, "--quiet", "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(dir.join("samples.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    // every failed row and a few successes, both sea states
    let mut picked: Vec<&Vec<&str>> = rows
        .iter()
        .filter(|r| r[col("result")] != "success")
        .collect();
    picked.extend(
        rows.iter()
            .filter(|r| r[col("result")] == "success")
            .step_by(8),
    );
    assert!(picked.len() >= 4, "{} rows", picked.len());
    let mut failed_seen = 0;
    for row in picked {
        let index = row[col("index")];
        let file = tmp(&format!("sample{index}.json"));
        let o = bin()
            .args(["campaign", tiny, "--sample-inputs", index])
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        std::fs::write(&file, &o.stdout).unwrap();
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        assert_eq!(v["operation"], "landing");
        assert_eq!(v["seed"].as_u64().unwrap().to_string(), row[col("seed")]);
        if !v["not_attempted"].is_null() {
            continue; // judged without a landing (wind limit, refused approach)
        }
        let rec = tmp(&format!("sample{index}.record.json"));
        let o = bin()
            .args(["land", "--inputs", file.to_str().unwrap(), "--record"])
            .arg(&rec)
            .output()
            .unwrap();
        assert!(matches!(o.status.code(), Some(0 | 1)), "{o:?}");
        let r: serde_json::Value = serde_json::from_slice(&std::fs::read(&rec).unwrap()).unwrap();
        assert_eq!(
            r["result"].as_str().unwrap(),
            row[col("result")],
            "sample {index}"
        );
        assert_eq!(
            r["first_failed"].as_str().unwrap_or(""),
            row[col("first_failed")],
            "sample {index}"
        );
        failed_seen += (row[col("result")] != "success") as usize;
        let num = |s: &str| -> f64 {
            if s.is_empty() {
                f64::NAN
            } else {
                s.parse().unwrap()
            }
        };
        let json_num = |x: &serde_json::Value| x.as_f64().unwrap_or(f64::NAN);
        let same = |a: f64, b: f64| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
        for (h, cell) in header.iter().zip(row.iter()) {
            let Some(k) = h.strip_prefix("margin_") else {
                continue;
            };
            if k == "w20_m_s" {
                continue; // the campaign's own criterion (the wind limit)
            }
            // −∞ is written as null in JSON and as "-inf" in the CSV
            let m = r["margins"][k].as_f64().unwrap_or(f64::NEG_INFINITY);
            assert!(
                same(m, num(cell)),
                "sample {index} margin {k}: {m} vs {cell}"
            );
        }
        for k in [
            "window_s",
            "stop_x_m",
            "rail_length_m",
            "peak_uav_accel_m_s2",
            "peak_carriage_accel_m_s2",
            "hold_down_n",
        ] {
            assert!(
                same(json_num(&r[k]), num(row[col(k)])),
                "sample {index} {k}: {} vs {}",
                r[k],
                row[col(k)]
            );
        }
    }
    assert!(failed_seen >= 3, "{failed_seen} failed rows replayed");
    // an index beyond the campaign is a usage error
    let o = bin()
        .args(["campaign", tiny, "--sample-inputs", "24"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("24 samples"));
}

/// A take-off row replays with `elektrail launch --inputs`, and `land`
/// refuses it naming `launch`.
#[test]
fn campaign_take_off_rows_replay_with_launch() {
    let scenario = tmp("takeoff.toml");
    std::fs::write(
        &scenario,
        "name = \"t\"\nsamples_per_sea_state = 2\noperation = \"takeoff\"\n[wind]\nu10_m_s = 5.0\n[[sea_state]]\nhs_m = 1.5\ntp_s = 8.0\n",
    )
    .unwrap();
    let dir = tmp("takeoff-out");
    let o = bin()
        .args(["campaign", scenario.to_str().unwrap(), "--quiet", "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(dir.join("samples.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let row: Vec<&str> = lines.nth(1).unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let o = bin()
        .args([
            "campaign",
            scenario.to_str().unwrap(),
            "--sample-inputs",
            row[0],
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let file = tmp("takeoff-sample.json");
    std::fs::write(&file, &o.stdout).unwrap();
    let rec = tmp("takeoff-sample.record.json");
    let o = bin()
        .args(["launch", "--inputs", file.to_str().unwrap(), "--record"])
        .arg(&rec)
        .output()
        .unwrap();
    assert!(matches!(o.status.code(), Some(0 | 1)), "{o:?}");
    let r: serde_json::Value = serde_json::from_slice(&std::fs::read(&rec).unwrap()).unwrap();
    assert_eq!(r["result"].as_str().unwrap(), row[col("result")]);
    assert_eq!(
        r["first_failed"].as_str().unwrap_or(""),
        row[col("first_failed")]
    );
    for (h, cell) in header.iter().zip(row.iter()) {
        if let Some(k) = h.strip_prefix("margin_") {
            if let Some(m) = r["margins"][k].as_f64() {
                assert_eq!(m.to_string(), *cell, "margin {k}");
            }
        }
    }
    let o = bin()
        .args(["land", "--inputs", file.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("elektrail launch --inputs"));
}

/// Review 5, F1-F3 (reproductions from /tmp/rv5cmp, on a barge-parametric
/// record written here): a coupling with every value in range that asks for
/// 6e7 steps, values that passed the checks and failed later without the
/// file's name (x_br_i below the carriage start, Hs 1e-300, a natural
/// period of 1e300 s, a rail heading of -1e300 rad), and `--seed` over a
/// record: the replay's record is the direct run's byte for byte.
#[test]
fn review5_replay_findings() {
    let (d5, d6, r6) = (tmp("rv5_d5.json"), tmp("rv5_d6.json"), tmp("rv5_r6.json"));
    let sea = ["--hs", "2", "--tp", "8", "--platform", "barge-parametric"];
    let direct = |seed: &str, rec: &Path| {
        let out = bin()
            .arg("land")
            .args(sea)
            .args(["--seed", seed, "--record"])
            .arg(rec)
            .output()
            .unwrap();
        assert!(matches!(out.status.code(), Some(0 | 1)), "{out:?}");
    };
    direct("5", &d5);
    direct("6", &d6);
    // F3: seed 5's record replayed with --seed 6 is seed 6's record
    let out = bin()
        .args(["land", "--seed", "6", "--inputs"])
        .arg(&d5)
        .arg("--record")
        .arg(&r6)
        .output()
        .unwrap();
    assert!(matches!(out.status.code(), Some(0 | 1)), "{out:?}");
    assert!(
        std::fs::read(&d6).unwrap() == std::fs::read(&r6).unwrap(),
        "the replay with --seed 6 is not the direct run's record"
    );
    let rec: serde_json::Value = serde_json::from_slice(&std::fs::read(&d5).unwrap()).unwrap();
    let edited = |f: &dyn Fn(&mut serde_json::Value)| {
        let mut r = rec.clone();
        f(&mut r["inputs"]);
        r.to_string()
    };
    // F1: 6e7 coupling steps (slow5.json): refused at once, named
    let slow = edited(&|i| {
        for k in ["dt_approach_s", "dt_s", "dt_window_s", "dt_rail_s"] {
            i["coupling"][k] = 1e-5.into();
        }
        i["coupling"]["t_max_s"] = 600.into();
        i["approach"]["distance_m"] = 5000.into();
    });
    let e = usage_error(&["land", "--inputs", "-"], &slow);
    assert!(
        e.contains("--inputs stdin: inputs.coupling.t_max_s") && e.contains("1e6 steps"),
        "{e}"
    );
    // F1: full-rate deck with 100 000 components over 600 s (slow6.json at 600 s)
    let deck = edited(&|i| {
        i["coupling"]["deck_node_s"] = 0.into();
        i["coupling"]["t_max_s"] = 600.into();
        i["sea"]["synthesis"]["n_components"] = 100_000.into();
    });
    let e = usage_error(&["land", "--inputs", "-"], &deck);
    assert!(e.contains("inputs.sea.synthesis.n_components"), "{e}");
    // F2: each named by the file and its field
    for (f, field) in [
        (
            &(|i: &mut serde_json::Value| i["x_br_i"] = 1e-300.into())
                as &dyn Fn(&mut serde_json::Value),
            "inputs.x_br_i",
        ),
        (
            &|i: &mut serde_json::Value| {
                i["sea"]["sea"]["spectrum"]["Jonswap"]["hs"] = 1e-300.into()
            },
            "inputs.sea.hs_m",
        ),
        (
            &|i: &mut serde_json::Value| {
                i["sea"]["response"]["Parametric"]["heave"]["natural_period_s"] = 1e300.into()
            },
            "natural_period_s",
        ),
        (
            &|i: &mut serde_json::Value| i["sea"]["rail"]["axis_heading_rad"] = (-1e300).into(),
            "rail_axis_heading_rad",
        ),
    ] {
        let e = usage_error(&["land", "--inputs", "-"], &edited(f));
        assert!(
            e.contains("--inputs stdin: inputs") && e.contains(field),
            "{e}"
        );
        assert!(!e.contains("underflow") && !e.contains("NaN"), "{e}");
    }
    // the launch: a natural period of 1e300 s was a NaN aircraft state
    let e = usage_error(
        &["launch", "--inputs", "-", "--seed", "1"],
        r#"{"sea": {"sea": {"spectrum": {"Jonswap": {"hs": 2.0, "tp": 8.0, "gamma": 2.0}}, "mean_direction_rad": 0.0, "spreading": null},
        "synthesis": {"n_components": 200, "seed": 0, "frequency_mode": "RandomWithinBin", "random_amplitudes": false, "omega_range": null, "anchor_interval": 256, "bin_mix": 0.5, "jitter": 0.5},
        "response": {"Parametric": {"surge": null, "sway": null, "heave": {"natural_period_s": 1e300, "damping_ratio": 0.1, "static_gain": 1.0, "rolloff_depth_m": 0.0, "length_m": 0.0, "beam_m": 0.0}, "roll": null, "pitch": null}},
        "platform_heading_rad": 0.0, "rail": {"x_m": 0.0, "y_m": 0.0, "z_m": 10.0, "axis_heading_rad": 0.0}}}"#,
    );
    assert!(
        e.contains("--inputs stdin: sea") && e.contains("natural_period_s"),
        "{e}"
    );
    // the CLI option too (was "carriage model: step size underflow")
    let e = usage_error(
        &["land", "--hs", "2", "--tp", "8", "--rail-heading", "1e300"],
        "",
    );
    assert!(
        e.contains("rail_axis_heading_rad") && e.contains("2π"),
        "{e}"
    );
}

/// Review 5 F6: a record is read without a JSON tree of the whole file, so
/// memory stays of the order of the file. A 64 MiB record whose inputs are
/// `{}` and whose other top-level fields are junk (an array of 3·10⁷ zeros,
/// 10⁶ junk keys) replays under a 300 MB address-space limit; read through
/// a `serde_json::Value` it peaked at 1.12 GB RSS and aborted under the
/// limit. The same junk as a bare inputs object is refused by name.
/// MALLOC_ARENA_MAX=1 as in waves_cli's memory test (extra arenas reserve
/// address space, not memory).
#[test]
fn junk_top_level_fields_cost_no_more_than_the_file() {
    let limit_kb = 300_000;
    let cap = 64usize << 20;
    let under_limit = |args: &[&str], path: &Path| {
        Command::new("sh")
            .env("MALLOC_ARENA_MAX", "1")
            .arg("-c")
            .arg(format!(
                "ulimit -v {limit_kb} && exec {} {} {}",
                env!("CARGO_BIN_EXE_elektrail"),
                args.join(" "),
                path.display()
            ))
            .output()
            .unwrap()
    };
    let write = |name: &str, head: &str, item: &dyn Fn(usize) -> String, tail: &str| {
        let mut s = String::with_capacity(cap);
        s.push_str(head);
        let mut k = 0;
        while s.len() + 40 + tail.len() < cap {
            s.push_str(&item(k));
            k += 1;
        }
        s.push_str(tail);
        let p = tmp(name);
        std::fs::write(&p, &s).unwrap();
        p
    };
    // an array of zeros
    let arr = write(
        "junk_array.json",
        r#"{"seed": 1, "inputs": {}, "junk": [0"#,
        &|_| ",0".to_string(),
        "]}",
    );
    // many junk keys
    let keys = write(
        "junk_keys.json",
        r#"{"seed": 1, "inputs": {}"#,
        &|k| format!(r#","j{k}":0"#),
        "}",
    );
    for p in [&arr, &keys] {
        let o = under_limit(&["land", "--inputs"], p);
        assert!(
            matches!(o.status.code(), Some(0 | 1)),
            "{}: {:?} {}",
            p.display(),
            o.status,
            String::from_utf8_lossy(&o.stderr)
        );
        assert!(String::from_utf8_lossy(&o.stdout).starts_with("result: success"));
    }
    // the same junk as a bare inputs object: an unknown field, named
    let bare = write(
        "junk_bare.json",
        r#"{"junk": [0"#,
        &|_| ",0".to_string(),
        "]}",
    );
    let o = under_limit(&["land", "--seed", "1", "--inputs"], &bare);
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.contains("unknown field `junk`"), "{e}");
    for p in [arr, keys, bare] {
        std::fs::remove_file(p).unwrap();
    }
}
