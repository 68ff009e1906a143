//! The rail-length optimiser (issue 11): the optimum re-simulated
//! independently, an infeasible bound named, reproducibility, the Table 13
//! floor, and the CLI's `--out` file reproduced by `paper` and `run`.
//! Small swarms keep these tests short; the full-size results are in
//! docs/optimisation.md.

mod common;

use std::process::Command;
use std::sync::OnceLock;

use elektrail::optimise::{
    evaluate, optimise, Bounds, Design, MotorChoice, Outcome, Problem, Settings,
};
use elektrail_model::run::{default_x_br_i, Inputs, Operation, Run, RunConfig, RunPhase};
use elektrail_model::{reproduce, simulate_phase, MotorLaw, PaperPhase, Parameters, Tolerances};
use proptest::prelude::*;

fn small(seed: u64) -> Settings {
    Settings {
        seed,
        restarts: 1,
        particles: 16,
        iterations: 12,
        refine_iterations: 30,
        ..Settings::default()
    }
}

/// One small optimisation shared by several tests.
fn outcome() -> &'static Outcome {
    static O: OnceLock<Outcome> = OnceLock::new();
    O.get_or_init(|| optimise(&Problem::paper(), &small(7), &|_, _| {}).unwrap())
}

#[test]
fn optimum_resimulated_independently_meets_every_constraint() {
    let out = outcome();
    assert!(out.feasible(), "{:?}", out.infeasible_because);
    // Through the TOML a user would get from --out.
    let p =
        Parameters::from_toml_str(&toml::to_string(&out.problem.params(&out.best.design)).unwrap())
            .unwrap();
    let tol = Tolerances::default();
    for ph in PaperPhase::ALL {
        let r = simulate_phase(&p, ph, tol).unwrap();
        assert!(
            !r.limit.exceeded,
            "{ph:?}: {} > {}",
            r.limit.peak_abs_m_s2, r.limit.limit_m_s2
        );
        assert!(r.limit.peak_abs_m_s2 <= r.limit.limit_m_s2);
        for s in &r.samples {
            assert!(
                (-p.f_br..=p.f_m).contains(&s.forces.f_motor),
                "{ph:?}: motor {}",
                s.forces.f_motor
            );
            if s.strain.is_finite() {
                assert!(s.strain <= p.e_max, "{ph:?}: strain {}", s.strain);
            }
        }
        if ph.is_acceleration() {
            assert!(
                (r.delta_v_m_s - p.v_sync).abs() < 1e-6,
                "{ph:?}: v_sync not reached"
            );
        }
        assert!(r.work.relative_residual < 1e-6);
    }
    // eqs. 27–30 as `elektrail paper` computes them: the optimiser's length.
    let rep = reproduce(&p, tol).unwrap();
    assert!((rep.lengths.system_m - out.best.length_m()).abs() < 1e-9);
    assert!(rep.lengths.system_m >= rep.lmd.system_m);
    // Whole runs as `elektrail run` does them (default x_br,i).
    for op in [Operation::Landing, Operation::Takeoff] {
        let cfg = RunConfig {
            x_br_i: default_x_br_i(&p).unwrap(),
            ..RunConfig::new(p.clone(), op).unwrap()
        };
        let mut r = Run::new(cfg).unwrap();
        r.advance(60.0, &Inputs::default()).unwrap();
        assert_eq!(r.phase, RunPhase::Stopped, "{op:?}: {:?}", r.failure);
        assert!(!r.limits_exceeded, "{op:?}: peak {}", r.peak_abs_accel);
        assert!(!r.takeoff_overrun);
        let seq: Vec<_> = r.switches.iter().map(|s| s.1).collect();
        let expect = match op {
            Operation::Landing => RunPhase::Synchronisation,
            Operation::Takeoff => RunPhase::MotorAcceleration,
        };
        assert!(
            seq.contains(&expect) || op == Operation::Takeoff,
            "{op:?}: {seq:?}"
        );
        assert!(seq.contains(&RunPhase::BllsDeceleration), "{op:?}: {seq:?}");
    }
    // Far shorter than the paper's design by its own equations (26.80 m).
    assert!(out.best.length_m() < 24.0, "{}", out.best.length_m());
}

#[test]
fn no_design_beats_the_table_13_floor() {
    let out = outcome();
    assert!(
        (out.lmd.system_m - 14.557).abs() < 1e-3,
        "{}",
        out.lmd.system_m
    );
    assert!(out.best.length_m() >= out.lmd.system_m);
    for f in out.front_accel.iter().chain(&out.front_cords) {
        assert!(f.length_m >= out.lmd.system_m, "{f:?}");
    }
    assert!(out.shortest_feasible_m.unwrap() >= out.lmd.system_m);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]
    /// Any design that meets the limits is at least as long as the linear
    /// motor at the limits (eq. 31); evaluation never panics.
    #[test]
    fn feasible_random_designs_respect_the_floor(
        x in prop::collection::vec(0.0f64..1.0, 6)
    ) {
        let b = Bounds::default();
        let (lo, hi) = b.corners(MotorChoice::AccelLimit, 1.0);
        let pt: Vec<f64> = x.iter().zip(lo.iter().zip(&hi)).map(|(u, (l, h))| l + u * (h - l)).collect();
        let d = b.decode(&pt, MotorChoice::AccelLimit, 1.0);
        let prob = Problem::paper();
        let e = evaluate(&prob, &d);
        if e.feasible() {
            prop_assert!(e.length_m() >= prob.lmd().system_m);
        }
        prop_assert!(e.cost().is_finite());
    }
}

#[test]
fn a_five_metre_rail_is_infeasible_and_says_why() {
    let prob = Problem {
        max_length: Some(5.0),
        ..Problem::paper()
    };
    let out = optimise(
        &prob,
        &Settings {
            particles: 8,
            iterations: 2,
            refine_iterations: 0,
            ..small(1)
        },
        &|_, _| {},
    )
    .unwrap();
    assert!(!out.feasible());
    let why = out.infeasible_because.as_deref().unwrap();
    assert!(why.starts_with("acceleration limits"), "{why}");
    assert!(why.contains("14.56"), "{why}");
    // The best design found violates the bound itself, by name.
    assert!(out
        .best
        .violated()
        .iter()
        .any(|c| c.name == "system_length"));
}

#[test]
fn a_bound_above_the_floor_but_below_the_reach_names_the_violated_constraints() {
    let prob = Problem {
        max_length: Some(15.0),
        ..Problem::paper()
    };
    let out = optimise(&prob, &small(3), &|_, _| {}).unwrap();
    assert!(!out.feasible());
    let why = out.infeasible_because.as_deref().unwrap();
    assert!(why.starts_with("no design meets every constraint"), "{why}");
    assert!(why.contains("system_length"), "{why}");
}

#[test]
fn same_seed_same_design() {
    let a = optimise(&Problem::paper(), &small(11), &|_, _| {}).unwrap();
    let b = optimise(&Problem::paper(), &small(11), &|_, _| {}).unwrap();
    assert_eq!(a.best.design, b.best.design);
    assert_eq!(a.best.length_m().to_bits(), b.best.length_m().to_bits());
    assert_eq!(a.evaluations, b.evaluations);
    assert_eq!(a.front_accel.len(), b.front_accel.len());
}

#[test]
fn evaluator_agrees_with_the_paper_reproduction() {
    // The paper's design with its constant motor force: 26.80 m and the
    // take-off acceleration over 5 g (docs/paper-reproduction.md §3, §4).
    let prob = Problem {
        motor: MotorChoice::Constant,
        ..Problem::paper()
    };
    let e = evaluate(&prob, &Design::of(&Parameters::default()));
    assert!((e.length_m() - 26.80).abs() < 0.01, "{}", e.length_m());
    assert!(!e.feasible());
    let v = e.violated();
    let names: Vec<&str> = v.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "run_takeoff.within_limits",
            "takeoff_acceleration.peak_accel"
        ]
    );
    let peak = v[1];
    assert!(
        (peak.value - 49.99).abs() < 0.01 && (peak.margin + 0.0192).abs() < 1e-3,
        "{peak:?}"
    );
    // With the feedback law the same cords meet every limit (longer take-off).
    let fb = Design {
        motor_law: MotorLaw::AccelLimit { fraction: 0.99 },
        ..Design::of(&Parameters::default())
    };
    let e = evaluate(&Problem::paper(), &fb);
    assert!(e.feasible(), "{:?}", e.violated());
    assert!(e.length_m() > 26.80);
}

#[test]
fn cli_out_file_is_reproduced_by_paper_and_run() {
    let dir = common::scratch_dir("optimise");
    let toml = dir.join("design.toml");
    let svg = dir.join("pareto.svg");
    let bin = env!("CARGO_BIN_EXE_elektrail");
    let o = Command::new(bin)
        .args([
            "optimise",
            "--seed",
            "5",
            "--restarts",
            "1",
            "--particles",
            "10",
            "--iterations",
            "6",
            "--refine-iterations",
            "10",
            "--json",
            "--out",
        ])
        .arg(&toml)
        .arg("--plot")
        .arg(&svg)
        .output()
        .unwrap();
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let l = v["outcome"]["best"]["lengths"]["system_m"]
        .as_f64()
        .unwrap();
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    let o = Command::new(bin)
        .args(["paper", "--json", "--params"])
        .arg(&toml)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let p: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let lp = p["lengths"]["system_m"]
        .as_f64()
        .unwrap_or_else(|| panic!("{p}"));
    assert!((lp - l).abs() < 1e-9, "paper {lp} vs optimise {l}");
    for op in ["landing", "takeoff"] {
        let o = Command::new(bin)
            .args(["run", "--operation", op, "--params"])
            .arg(&toml)
            .output()
            .unwrap();
        assert_eq!(
            o.status.code(),
            Some(0),
            "{op}: {}",
            String::from_utf8_lossy(&o.stdout)
        );
    }
    // An impossible bound: exit 1 (evaluated and failed), the reason named.
    let o = Command::new(bin)
        .args([
            "optimise",
            "--max-length",
            "5",
            "--restarts",
            "1",
            "--particles",
            "4",
            "--iterations",
            "1",
            "--refine-iterations",
            "0",
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("infeasible: acceleration limits"), "{text}");
    // Bad input: exit 2, the field named.
    let o = Command::new(bin)
        .args(["optimise", "--headwind", "30"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("headwind"));
    std::fs::remove_dir_all(&dir).ok();
}
