//! A campaign on an RAO table file (`rao_csv`, `rao_mirror` in the
//! scenario: the shared sea options' `--rao-csv FILE --rao-mirror`), as a
//! user runs it: the campaign runs, its samples replayed with `elektrail
//! land --rao-csv … --seed …` give the rows' results and margins and the
//! record `land --inputs` gives for `--sample-inputs`; the table's text is
//! recorded in campaign.json, so shards merge (and finalise) to the single
//! run's bytes with the file gone, and `--resume` refuses a changed file; a
//! missing or malformed table is a named error with exit code 2.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use elektrail::campaign::store::RESULT_FILES;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_elektrail"))
}

/// The scenario, relative to the crate: its `rao_csv` is relative to it.
const SCENARIO: &str = "tests/data/campaign_rao.toml";
/// The table it names.
const TABLE: &str = "examples/scenarios/semisub_coarse_rao.csv";

fn repo(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)
}

fn tmp(name: &str) -> PathBuf {
    let d = common::scratch_dir("campaign-rao").join(name);
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn ok(o: Output) -> Output {
    assert!(
        o.status.success(),
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

fn campaign(scenario: &Path, out: &Path, extra: &[&str]) -> Output {
    bin()
        .arg("campaign")
        .arg(scenario)
        .args(["--quiet", "--out"])
        .arg(out)
        .args(extra)
        .output()
        .unwrap()
}

fn results(dir: &Path) -> Vec<(String, Vec<u8>)> {
    RESULT_FILES
        .iter()
        .chain(["manifest.json", "campaign.json"].iter())
        .map(|f| {
            (
                f.to_string(),
                std::fs::read(dir.join(f)).unwrap_or_else(|e| panic!("{}/{f}: {e}", dir.display())),
            )
        })
        .collect()
}

/// Equal bits, or both NaN.
fn same(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

/// The campaign runs on the table; its failed samples and some successes
/// replayed as `elektrail land --rao-csv TABLE --rao-mirror --hs --tp
/// --rail-heading --seed --wind --wind-from --turbulence --tolerances` give the row's
/// result, first_failed, stop position and every margin bit for bit, and
/// the same record bytes as the sample's `--sample-inputs` file through
/// `land --inputs` (which needs no table file: the table is in the inputs).
#[test]
fn samples_replay_as_land_with_the_rao_csv() {
    let d = tmp("replay");
    std::fs::create_dir_all(&d).unwrap();
    let out = d.join("out");
    ok(campaign(&repo(SCENARIO), &out, &[]));
    let meta: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("campaign.json")).unwrap()).unwrap();
    let table = std::fs::read_to_string(repo(TABLE)).unwrap();
    assert_eq!(
        meta["scenario_files"]["../../examples/scenarios/semisub_coarse_rao.csv"]
            .as_str()
            .unwrap(),
        table,
        "campaign.json records the table's text"
    );
    let csv = std::fs::read_to_string(out.join("samples.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let num = |s: &str| -> f64 {
        match s {
            "" => f64::NAN,
            "-inf" => f64::NEG_INFINITY,
            _ => s.parse().unwrap(),
        }
    };
    // campaign_rao.toml's [tolerances]
    let tol = d.join("tolerances.toml");
    std::fs::write(
        &tol,
        "dx_m = 0.15\ndz_m = 0.05\nsink_rate_m_s = 0.25\ndpitch_rad = 0.03\n",
    )
    .unwrap();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    // every failed row and every third success, both sea states
    let mut picked: Vec<&Vec<&str>> = rows
        .iter()
        .filter(|r| r[col("result")] != "success")
        .collect();
    picked.extend(
        rows.iter()
            .filter(|r| r[col("result")] == "success")
            .step_by(3),
    );
    let (mut replayed, mut failed) = (0, 0);
    for v in picked {
        let i = v[col("index")];
        let rec = d.join(format!("land-{i}.json"));
        let o = bin()
            .args(["land", "--hs", v[col("hs_m")], "--tp", v[col("tp_s")]])
            .arg("--rao-csv")
            .arg(repo(TABLE))
            .args(["--rao-mirror", "--rail-heading", "180"])
            .args(["--seed", v[col("seed")]])
            .args(["--wind", v[col("wind_w20_m_s")]])
            .args(["--wind-from", v[col("wind_from_deg")], "--turbulence"])
            .arg("--tolerances")
            .arg(&tol)
            .arg("--record")
            .arg(&rec)
            .output()
            .unwrap();
        let success = v[col("result")] == "success";
        assert_eq!(
            o.status.code(),
            Some(if success { 0 } else { 1 }),
            "sample {i}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let r: serde_json::Value = serde_json::from_slice(&std::fs::read(&rec).unwrap()).unwrap();
        assert_eq!(
            r["result"].as_str().unwrap(),
            v[col("result")],
            "sample {i}"
        );
        assert_eq!(
            r["first_failed"].as_str().unwrap_or(""),
            v[col("first_failed")],
            "sample {i}"
        );
        assert!(
            same(r["stop_x_m"].as_f64().unwrap(), num(v[col("stop_x_m")])),
            "sample {i} stop_x_m"
        );
        failed += !success as usize;
        let mut margins = 0;
        for (h, cell) in header.iter().zip(v) {
            let Some(k) = h.strip_prefix("margin_") else {
                continue;
            };
            if k == "w20_m_s" {
                continue; // the campaign's own criterion (the wind limit)
            }
            // −∞ is written as null in JSON and as "-inf" in the CSV
            let m = r["margins"][k].as_f64().unwrap_or(f64::NEG_INFINITY);
            assert!(same(m, num(cell)), "sample {i} margin {k}: {m} vs {cell}");
            margins += 1;
        }
        assert!(margins >= 5, "{margins} margins compared");
        // the sample's replay file: the same record, byte for byte
        let o = ok(bin()
            .arg("campaign")
            .arg(repo(SCENARIO))
            .args(["--sample-inputs", i])
            .output()
            .unwrap());
        let inputs = d.join(format!("sample-{i}.json"));
        std::fs::write(&inputs, &o.stdout).unwrap();
        let rec2 = d.join(format!("inputs-{i}.json"));
        let o = bin()
            .arg("land")
            .arg("--inputs")
            .arg(&inputs)
            .arg("--record")
            .arg(&rec2)
            .output()
            .unwrap();
        assert!(matches!(o.status.code(), Some(0 | 1)), "{o:?}");
        assert!(
            std::fs::read(&rec).unwrap() == std::fs::read(&rec2).unwrap(),
            "sample {i}: land --inputs (sample-inputs) and land --rao-csv records differ"
        );
        replayed += 1;
    }
    // campaign_rao.toml's rows: 9 failed (dz_m, sink_rate_m_s), 15 succeeded
    assert!(
        failed >= 3 && replayed >= failed + 3,
        "{failed} of {replayed}"
    );
}

/// The scenario and its table copied to a scratch tree (the same relative
/// layout, so the same scenario text): shards merge to the single run's
/// bytes after the table was deleted (finalised from campaign.json's
/// record); an unfinished run resumes to them with the table deleted (from
/// the record, a warning) or as it was; `--resume` with a changed table is
/// refused (exit 2).
#[test]
fn shards_merge_and_resume_without_or_with_a_changed_file() {
    let single = tmp("single");
    ok(campaign(&repo(SCENARIO), &single, &[]));
    let root = tmp("tree");
    for rel in [SCENARIO, TABLE] {
        let to = root.join(rel);
        std::fs::create_dir_all(to.parent().unwrap()).unwrap();
        std::fs::copy(repo(rel), &to).unwrap();
    }
    let scenario = root.join(SCENARIO);
    let (s1, s2, merged) = (root.join("s1"), root.join("s2"), root.join("merged"));
    ok(campaign(&scenario, &s1, &["--shard", "1/2"]));
    ok(campaign(&scenario, &s2, &["--shard", "2/2"]));
    let table = std::fs::read_to_string(root.join(TABLE)).unwrap();
    std::fs::remove_file(root.join(TABLE)).unwrap();
    ok(bin()
        .arg("merge")
        .arg(&s1)
        .arg(&s2)
        .arg("--out")
        .arg(&merged)
        .output()
        .unwrap());
    assert_eq!(results(&single), results(&merged));
    // an unfinished run (the single run's campaign.json and one chunk)
    // resumed with the table gone: completed from the record to the same bytes
    let partial = |name: &str| {
        let p = root.join(name);
        std::fs::create_dir_all(p.join("chunks")).unwrap();
        std::fs::copy(single.join("campaign.json"), p.join("campaign.json")).unwrap();
        std::fs::copy(
            s1.join("chunks/00000000.csv"),
            p.join("chunks/00000000.csv"),
        )
        .unwrap();
        p
    };
    let part = partial("part");
    // another campaign over it is refused, naming this one's scenario (from
    // the record: the table is gone)
    let o = campaign(&repo("tests/data/campaign_tiny.toml"), &part, &[]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("unfinished run of another campaign (scenario `tiny on an RAO table`"),
        "{err}"
    );
    let o = ok(campaign(&scenario, &part, &["--resume"]));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("does not exist: the table recorded in the campaign's campaign.json is used"),
        "{err}"
    );
    let said = String::from_utf8_lossy(&o.stdout);
    assert!(said.contains("; 4 resumed from"), "{said}"); // chunk 0: 4 samples
    assert_eq!(results(&single), results(&part));
    // with a changed table: a different campaign, refused
    std::fs::write(root.join(TABLE), format!("{table}# changed\n")).unwrap();
    let part2 = partial("part2");
    let o = campaign(&scenario, &part2, &["--resume"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("its RAO file"), "{err}");
    // the table as it was: resumed to the same bytes
    std::fs::write(root.join(TABLE), &table).unwrap();
    ok(campaign(&scenario, &part2, &["--resume"]));
    assert_eq!(results(&single), results(&part2));
}

/// A missing table, a malformed row, a Tp outside the table's period range:
/// exit code 2, the error naming the scenario file and line, the field, and
/// for a bad row the table file, its line and column; nothing written.
#[test]
fn bad_rao_files_are_named_with_exit_2() {
    let d = tmp("bad");
    std::fs::create_dir_all(&d).unwrap();
    std::fs::write(
        d.join("bad.csv"),
        "dof,omega_rad_s,heading_rad,amp,phase_rad\nheave,0.5,0,1,0\nheave,0.6,0,x,0\n",
    )
    .unwrap();
    std::fs::copy(repo(TABLE), d.join("table.csv")).unwrap();
    let s = d.join("s.toml");
    for (text, line, needles) in [
        (
            "name = \"x\"\nrao_csv = \"missing.csv\"\n[[sea_state]]\nhs_m = 1\ntp_s = 8\n",
            2,
            vec!["rao_csv", "missing.csv", "No such file"],
        ),
        (
            "name = \"x\"\nrao_csv = \"bad.csv\"\n[[sea_state]]\nhs_m = 1\ntp_s = 8\n",
            2,
            vec!["rao_csv", "bad.csv", "line 3", "column `amp`"],
        ),
        (
            // an endless file is read up to the bound, then refused (the
            // old reader grew to 5.5 GB in 20 s and never ended)
            "name = \"x\"\nrao_csv = \"/dev/zero\"\n[[sea_state]]\nhs_m = 1\ntp_s = 8\n",
            2,
            vec!["rao_csv", "/dev/zero: more than 64 MiB: an RAO table"],
        ),
        (
            // the coarse table reaches 3 rad/s: Tp >= 2π/3 = 2.094 s
            "name = \"x\"\nrao_csv = \"table.csv\"\nrao_mirror = true\n[[sea_state]]\nhs_m = 0.05\ntp_s = 2.0\n",
            6,
            vec!["sea_state[0].tp_s", "period range of rao_csv table.csv (2.094 <= Tp"],
        ),
    ] {
        std::fs::write(&s, text).unwrap();
        let out = d.join("out");
        let o = campaign(&s, &out, &[]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert!(err.contains(&format!("{}:{line}:", s.display())), "{err}");
        for n in needles {
            assert!(err.contains(n), "{n}: {err}");
        }
        assert!(!out.join("campaign.json").exists());
    }
}

/// `land --rao-csv /dev/zero` and `campaign /dev/zero` (an endless file)
/// end with exit 2 and the error naming the file and its bound, after
/// reading that many bytes.
#[test]
fn endless_input_files_are_refused_at_their_bound() {
    if !Path::new("/dev/zero").exists() {
        return;
    }
    let o = bin()
        .args(["land", "--hs", "1", "--tp", "8", "--rao-csv", "/dev/zero"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--rao-csv: /dev/zero: more than 64 MiB: an RAO table is at most that"),
        "{err}"
    );
    let out = tmp("zero-scenario");
    let o = campaign(Path::new("/dev/zero"), &out, &[]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("/dev/zero: more than 4 MiB: a scenario file is at most that"),
        "{err}"
    );
    assert!(!out.join("campaign.json").exists());
}

/// examples/scenarios/semisub_coarse_rao.csv is what its header says: the
/// semisub preset's response at its rows' (ω, β), amp = |H|, phase_rad =
/// arg H (to 1e-12 relative: the rows are the shortest round-trip decimals),
/// every DOF on ω 0.15 … 3 rad/s and headings 0 … π.
#[test]
fn the_example_table_is_the_semisub_presets_response() {
    let text = std::fs::read_to_string(repo(TABLE)).unwrap();
    let preset = wave_motion::PlatformPreset::SemiSub.response();
    let mut rows = 0;
    let mut dofs = std::collections::BTreeSet::new();
    let (mut w_lo, mut w_hi, mut b_hi) = (f64::INFINITY, 0.0_f64, 0.0_f64);
    for line in text.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let v: Vec<&str> = line.split(',').collect();
        let dof = wave_motion::Dof::parse(v[0]).unwrap();
        let [w, b, amp, phase] = [1, 2, 3, 4].map(|i| v[i].parse::<f64>().unwrap());
        let h = preset.rao(dof, w, b);
        let d = h - wave_motion::Complex::from_polar(amp, phase);
        assert!(d.abs() <= 1e-12 * h.abs().max(1.0), "{line}: preset {h:?}");
        dofs.insert(dof.name());
        (w_lo, w_hi, b_hi) = (w_lo.min(w), w_hi.max(w), b_hi.max(b));
        rows += 1;
    }
    assert_eq!(dofs.len(), 6);
    assert_eq!((w_lo, w_hi, b_hi), (0.15, 3.0, std::f64::consts::PI));
    assert_eq!(rows, 6 * 20 * 5);
}
