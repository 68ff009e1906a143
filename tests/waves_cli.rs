//! `elektrail waves` as a user meets it: CSV header and units, printed summary,
//! along-track acceleration from surge, RAO-table options and clear errors.

mod common;

use std::path::PathBuf;
use std::process::{Command, Output};

fn tmp(name: &str) -> PathBuf {
    common::scratch_dir("waves-cli").join(name)
}

fn waves(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_elektrail"))
        .arg("waves")
        .args(args)
        .output()
        .expect("run elektrail")
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// Run, expect success, return (stdout, stderr, csv).
fn ok(args: &[&str], out: &PathBuf) -> (String, String, String) {
    let mut a = args.to_vec();
    let o = out.to_str().unwrap();
    a.extend(["--out", o]);
    let r = waves(&a);
    assert!(
        r.status.success(),
        "{args:?}: {}\n{}",
        text(&r.stdout),
        text(&r.stderr)
    );
    (
        text(&r.stdout),
        text(&r.stderr),
        std::fs::read_to_string(out).unwrap(),
    )
}

/// Run, expect failure, return stderr.
fn fails(args: &[&str]) -> String {
    let out = tmp("fail.csv");
    let mut a = args.to_vec();
    a.extend(["--out", out.to_str().unwrap()]);
    let r = waves(&a);
    assert!(!r.status.success(), "{args:?} should fail");
    text(&r.stderr)
}

fn column(csv: &str, name: &str) -> Vec<f64> {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let j = header.iter().position(|h| *h == name).unwrap();
    lines
        .map(|l| l.split(',').nth(j).unwrap().parse().unwrap())
        .collect()
}

#[test]
fn header_units_summary_and_along_track_acceleration() {
    let out = tmp("deck.csv");
    let (stdout, _, csv) = ok(
        &[
            "--hs",
            "2.5",
            "--tp",
            "8",
            "--platform",
            "semisub",
            "--duration",
            "1800",
            "--seed",
            "11",
        ],
        &out,
    );
    let header = csv.lines().next().unwrap();
    assert_eq!(
        header,
        "t_s,eta_m,heave_m,roll_rad,pitch_rad,heave_rate_m_s,rail_x_m,rail_y_m,rail_z_m,\
rail_vz_m_s,rail_az_m_s2,rail_pitch_rad,rail_pitch_rate_rad_s,accel_along_m_s2,\
accel_lateral_m_s2,accel_normal_m_s2"
    );
    // every column after t_s carries a unit suffix
    for h in header.split(',') {
        assert!(
            ["_s", "_m", "_rad", "_m_s", "_m_s2", "_rad_s"]
                .iter()
                .any(|u| h.ends_with(u)),
            "{h}"
        );
    }
    assert_eq!(csv.lines().count(), 1 + 18_001);
    for want in [
        "Hs  = ",
        "Tp  = 8.00 s",
        "significant heave rate",
        "rail inclination",
        "CAP 437 limit",
        "max |accel_along|",
    ] {
        assert!(stdout.contains(want), "missing `{want}` in\n{stdout}");
    }
    // Hs from the record close to 2.5 m
    let hs: f64 = stdout.split("Hs  = ").nth(1).unwrap()[..5].parse().unwrap();
    assert!((hs - 2.5).abs() < 0.25, "{hs}");
    // surge gives the rail (at the reference point) an along-track acceleration
    let along = column(&csv, "accel_along_m_s2");
    let max = along.iter().fold(0.0f64, |m, a| m.max(a.abs()));
    let rms = (along.iter().map(|a| a * a).sum::<f64>() / along.len() as f64).sqrt();
    assert!((0.05..1.0).contains(&max), "max |accel_along| {max}");
    assert!((0.05..0.3).contains(&rms), "rms accel_along {rms}");
    let printed: f64 = stdout
        .split("max |accel_along| = ")
        .nth(1)
        .unwrap()
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!((printed - max).abs() < 1e-3, "{printed} vs {max}");
}

#[test]
fn bad_arguments_name_the_argument() {
    let base = ["--hs", "2.5", "--tp", "8"];
    let with = |extra: &[&str]| -> Vec<String> {
        base.iter()
            .chain(extra)
            .map(|s| s.to_string())
            .collect::<Vec<_>>()
    };
    let cases: Vec<(Vec<String>, &str)> = vec![
        (
            vec!["--hs", "-1", "--tp", "8"]
                .into_iter()
                .map(String::from)
                .collect(),
            "--hs",
        ),
        (
            vec!["--hs", "2.5", "--tp", "0"]
                .into_iter()
                .map(String::from)
                .collect(),
            "--tp",
        ),
        (with(&["--gamma", "20"]), "--gamma"),
        (with(&["--dt", "2"]), "--dt"),
        (with(&["--dt", "0"]), "--dt"),
        (with(&["--duration", "-5"]), "--duration"),
        (with(&["--platform", "tanker"]), "--platform"),
        (with(&["--components", "0"]), "--components"),
        (with(&["--spreading", "0.1"]), "--spreading"),
        (vec!["--hs".to_string(), "2.5".to_string()], "--tp"),
        (with(&["--rao-mirror"]), "--rao-csv"),
        (
            with(&["--platform", "spar", "--rao-csv", "x.csv"]),
            "--platform",
        ),
    ];
    for (args, want) in cases {
        let a: Vec<&str> = args.iter().map(String::as_str).collect();
        let e = fails(&a);
        assert!(e.contains(want), "{a:?}: `{e}` should name `{want}`");
    }
    assert!(fails(&["--hs", "2.5", "--tp", "8", "--gamma", "20"]).contains("1 <= gamma <= 10"));
    assert!(fails(&["--hs", "2.5", "--tp", "8", "--dt", "2"]).contains("too coarse"));
}

#[test]
fn time_column_resolves_small_dt() {
    let out = tmp("fine.csv");
    let (_, _, csv) = ok(
        &[
            "--hs",
            "2.5",
            "--tp",
            "8",
            "--duration",
            "0.001",
            "--dt",
            "0.00005",
        ],
        &out,
    );
    let t = column(&csv, "t_s");
    assert_eq!(t.len(), 21);
    for (k, &tk) in t.iter().enumerate() {
        assert!((tk - k as f64 * 5e-5).abs() < 1e-9, "row {k}: {tk}");
    }
    // default dt 0.1 keeps the short format
    let (_, _, csv) = ok(&["--hs", "2.5", "--tp", "8", "--duration", "1"], &out);
    assert!(csv.lines().nth(2).unwrap().starts_with("0.1000,"));
}

fn half_circle_csv() -> String {
    // heave + roll of a small symmetric body over headings 0 … π only
    let mut s = String::from("dof,omega_rad_s,heading_rad,amp,phase_rad\n");
    for h in [0.0, 0.25, 0.5, 0.75, 1.0] {
        let b = h * std::f64::consts::PI;
        for k in 1..=20 {
            let w = 0.1 * k as f64;
            s.push_str(&format!("heave,{w},{b},1,0\n"));
            s.push_str(&format!(
                "roll,{w},{b},{},{}\n",
                0.01 * f64::sin(b).abs(),
                -std::f64::consts::FRAC_PI_2
            ));
        }
    }
    s
}

#[test]
fn rao_table_half_circle_needs_mirror_and_high_omega_warns() {
    let rao = tmp("half.csv");
    std::fs::write(&rao, half_circle_csv()).unwrap();
    let r = rao.to_str().unwrap();
    let e = fails(&["--hs", "2.5", "--tp", "8", "--rao-csv", r]);
    assert!(
        e.contains("--rao-csv") && e.contains("headings cover only") && e.contains("--rao-mirror"),
        "{e}"
    );
    let out = tmp("mirrored.csv");
    let (_, stderr, csv) = ok(
        &[
            "--hs",
            "2.5",
            "--tp",
            "8",
            "--rao-csv",
            r,
            "--rao-mirror",
            "--wave-dir-deg",
            "-90",
            "--duration",
            "600",
        ],
        &out,
    );
    // β = −90°: mirrored roll responds (the unmirrored wrap would have interpolated 0 … π)
    let roll = column(&csv, "roll_rad");
    assert!(roll.iter().any(|r| r.abs() > 1e-4));
    // table stops at 2 rad/s, waves reach 6 ωp ≈ 4.7 rad/s: zero RAO above, with a warning
    assert!(
        stderr.contains("warning") && stderr.contains("2.000 rad/s"),
        "{stderr}"
    );
}

/// `land` and `launch` apply the same validity and RAO-coverage rules as
/// `waves`/`run` (for the sea they synthesise from `Seeds::split(seed).sea`)
/// and carry the warnings in their `--json` summary, not only on stderr.
#[test]
fn land_and_launch_json_carry_the_sea_warnings() {
    let rao = tmp("half-land.csv");
    std::fs::write(&rao, half_circle_csv()).unwrap();
    let r = rao.to_str().unwrap();
    for cmd in ["land", "launch"] {
        let o = Command::new(env!("CARGO_BIN_EXE_elektrail"))
            .args([
                cmd,
                "--hs",
                "2.5",
                "--tp",
                "8",
                "--rao-csv",
                r,
                "--rao-mirror",
                "--json",
            ])
            .output()
            .unwrap();
        let (stdout, stderr) = (text(&o.stdout), text(&o.stderr));
        assert!(matches!(o.status.code(), Some(0 | 1)), "{cmd}: {stderr}");
        let j: serde_json::Value = serde_json::from_str(&stdout).expect("json");
        let w = j["warnings"].as_array().expect("warnings array");
        assert!(
            w.iter()
                .any(|w| w.as_str().unwrap().contains("2.000 rad/s")),
            "{cmd}: {w:?}"
        );
        assert!(
            stderr.contains("warning") && stderr.contains("2.000 rad/s"),
            "{stderr}"
        );
        // a steep but possible sea: DNV-RP-C205's limiting steepness
        let o = Command::new(env!("CARGO_BIN_EXE_elektrail"))
            .args([cmd, "--hs", "8", "--tp", "8", "--json"])
            .output()
            .unwrap();
        let j: serde_json::Value = serde_json::from_str(&text(&o.stdout)).expect("json");
        assert!(
            j["warnings"]
                .as_array()
                .unwrap()
                .iter()
                .any(|w| w.as_str().unwrap().contains("DNV-RP-C205")),
            "{cmd}: {j}"
        );
        // and none for a moderate sea
        let o = Command::new(env!("CARGO_BIN_EXE_elektrail"))
            .args([cmd, "--hs", "1", "--tp", "8", "--json"])
            .output()
            .unwrap();
        let j: serde_json::Value = serde_json::from_str(&text(&o.stdout)).expect("json");
        assert_eq!(j["warnings"], serde_json::json!([]), "{cmd}");
    }
}

#[test]
fn per_dof_table_shows_roll_in_beam_seas_with_cap437_limits() {
    let out = tmp("beam.csv");
    let (stdout, stderr, _) = ok(
        &[
            "--hs",
            "2.5",
            "--tp",
            "8",
            "--platform",
            "barge",
            "--wave-heading",
            "90",
            "--duration",
            "1200",
        ],
        &out,
    );
    assert!(
        stdout.contains("deck: barge, Hs 2.5 m, Tp 8 s, waves 90°, seed 11, rail (20, 0, 15) m"),
        "{stdout}"
    );
    let row = |name: &str| -> Vec<f64> {
        let l = stdout
            .lines()
            .find(|l| l.starts_with(&format!("{name:<17} ")))
            .unwrap_or_else(|| panic!("no row {name}"));
        l[17..]
            .split_whitespace()
            .skip(1)
            .take(3)
            .map(|x| x.parse().unwrap())
            .collect()
    };
    let roll = row("roll");
    let pitch = row("pitch");
    assert!(roll[2] > 1.0, "beam seas roll a barge: {roll:?}");
    assert!(pitch[2] < 1e-6, "and do not pitch it: {pitch:?}");
    assert!(
        (roll[1] - 2.0 * roll[0]).abs() < 1e-3,
        "significant amplitude = 2σ"
    );
    for name in [
        "surge",
        "sway",
        "heave",
        "yaw",
        "rail heave rate",
        "rail inclination",
    ] {
        row(name);
    }
    assert!(
        stdout.contains("sig. <= 1.3 m/s")
            && stdout.contains("max <= 3.5 deg")
            && stdout.contains("max <= 3 deg")
    );
    assert!(
        stdout.contains("EXCEEDED") && stdout.contains("EXCEEDS CAP 437"),
        "9° roll > 3°"
    );
    assert!(
        !stderr.contains("synthesising"),
        "no progress bar when stderr is not a terminal"
    );
}

#[test]
fn long_record_plot_is_an_excerpt_plus_spectra_with_inputs_in_the_title() {
    let out = tmp("long.csv");
    let svg = tmp("long.svg");
    let (_, _, csv) = ok(
        &[
            "--hs",
            "3",
            "--tp",
            "10",
            "--platform",
            "spar",
            "--seed",
            "4",
            "--duration",
            "1800",
            "--plot",
            svg.to_str().unwrap(),
        ],
        &out,
    );
    assert_eq!(
        csv.lines().count(),
        1 + 18_001,
        "the CSV keeps every sample"
    );
    let s = std::fs::read_to_string(&svg).unwrap();
    assert!(
        s.contains("spar, Hs 3 m, Tp 10 s") && s.contains("seed 4"),
        "title carries the inputs"
    );
    assert!(s.contains("first 300 s of 1800 s") && s.contains("spectra (Welch)"));
    assert!(s.contains("CAP 437"));
    assert!(
        !s.contains(">-0.0<") && !s.contains(">-0<"),
        "no negative-zero ticks"
    );
    assert!(
        s.len() < 1_000_000,
        "excerpt, not every sample: {} bytes",
        s.len()
    );
}

#[test]
fn memory_does_not_grow_with_the_duration() {
    // 5·10⁵ samples: the CSV text alone would be ~100 MB if held in memory;
    // under an 80 MB address-space limit only the streaming writer succeeds
    // (it runs in 40 MB). MALLOC_ARENA_MAX=1: glibc reserves 64 MB of
    // address space (not memory) for each extra malloc arena, which a thread
    // gets when the main arena is contended — on a loaded machine that alone
    // broke the limit (seen 18 Dec 2026, load 10: "memory allocation of
    // 131072 bytes failed"); the limit is meant for what the process holds.
    let st = Command::new("sh")
        .env("MALLOC_ARENA_MAX", "1")
        .arg("-c")
        .arg(format!(
            "ulimit -v 80000 && exec {} waves --hs 2.5 --tp 8 --duration 50000 --components 20 --out /dev/null",
            env!("CARGO_BIN_EXE_elektrail")
        ))
        .output()
        .unwrap();
    assert!(st.status.success(), "{}", text(&st.stderr));
    assert!(text(&st.stdout).contains("wrote 500001 samples"));
}

/// BEM presets: `--viscous-damping` replaces the preset's B_v (more pitch
/// damping, less pitch), a `--hydro-json` database gives the same record as
/// the preset built from it, and the damping options are rejected where they
/// cannot apply, naming the option.
#[test]
fn viscous_damping_and_hydro_json() {
    let out = tmp("vd.csv");
    let sea = ["--hs", "2.5", "--tp", "8", "--duration", "600"];
    let base = [&sea[..], &["--platform", "barge"]].concat();
    let sig_pitch = |csv: &str| {
        let p = column(csv, "pitch_rad");
        let m = p.iter().sum::<f64>() / p.len() as f64;
        (p.iter().map(|x| (x - m).powi(2)).sum::<f64>() / p.len() as f64).sqrt()
    };
    let (_, _, csv0) = ok(&base, &out);
    let db = wave_motion::PlatformPreset::Barge.hydro_db().unwrap();
    let mut b = db.viscous_damping;
    b[4] *= 4.0; // pitch
    let list = b.map(|x| x.to_string()).join(",");
    let mut a = base.to_vec();
    a.extend(["--viscous-damping", &list]);
    let (_, _, csv1) = ok(&a, &out);
    let (s0, s1) = (sig_pitch(&csv0), sig_pitch(&csv1));
    assert!(s1 < 0.95 * s0, "pitch σ {s1} with 4× pitch damping vs {s0}");
    // the database file itself (what --hydro-json reads) gives the preset's record
    let file = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/wave-motion/data/barge.hydro.json"
    );
    let (_, _, csv2) = ok(&[&sea[..], &["--hydro-json", file]].concat(), &out);
    assert_eq!(column(&csv2, "pitch_rad"), column(&csv0, "pitch_rad"));
    // errors name the option
    for (args, want) in [
        (vec!["--viscous-damping", "1,2,3"], "need 6"),
        (vec!["--viscous-damping", "0,0,0,-1,0,0"], "roll = -1"),
        (
            vec![
                "--platform",
                "barge-parametric",
                "--viscous-damping",
                "0,0,0,0,0,0",
            ],
            "--viscous-damping",
        ),
        (
            vec!["--rao-csv", "x.csv", "--viscous-damping", "0,0,0,0,0,0"],
            "--viscous-damping",
        ),
        (vec!["--hydro-json", "/nonexistent.json"], "--hydro-json"),
        (
            vec!["--platform", "spar", "--hydro-json", file],
            "--platform",
        ),
    ] {
        let mut a = vec!["--hs", "2.5", "--tp", "8"];
        a.extend(args.iter().copied());
        let e = fails(&a);
        assert!(e.contains(want), "{a:?}: `{e}` should mention `{want}`");
    }
}
