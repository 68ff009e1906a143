//! Review 4, F3: a serialised FMU state whose checksum is valid (re-sealed
//! after the change, as a master or a bug writing the bytes would leave it)
//! but whose step log holds an input outside its variable's declared range,
//! or whose step times do not follow on from each other or do not add up to
//! the restored time, is refused by fmi2DeSerializeFMUstate (fmi2Error, the
//! reason logged). Before, ElektRail's landing mode held a replayed log to
//! ±1e9 only and no model checked the logged times. Every case: the
//! untouched state re-sealed the same way loads (so the re-sealing is not
//! what is refused); in-process and the packaged .so.
mod common;

use elektrail_fmu::harness::{Fmi2Api, Slave, Value};
use elektrail_fmu::models::elektrail::ElektRail;
use elektrail_fmu::models::platform_motion::PlatformMotion;
use elektrail_fmu::models::uav_approach::UavApproach;
use elektrail_fmu::CoSimModel;
use sha2::Digest;

/// The range of the model bytes in a serialised state (layout in
/// docs/fmi-layer.md, "FMU state").
fn model_range(bytes: &[u8]) -> std::ops::Range<usize> {
    let u64_at = |i: usize| u64::from_le_bytes(bytes[i..i + 8].try_into().unwrap()) as usize;
    assert_eq!(&bytes[..8], b"ELKFMU2S");
    let guid_len = u64_at(12);
    // GUID, machine state u8, time, start time, stop flag u8 + f64
    let at = 20 + guid_len + 1 + 8 + 8 + 1 + 8;
    let n = u64_at(at);
    at + 8..at + 8 + n
}

/// `bytes` with the first occurrence of `from`'s bit pattern inside the
/// model bytes replaced by `to` (`None`: unchanged), checksum recomputed.
fn resealed(bytes: &[u8], change: Option<(f64, f64)>) -> Vec<u8> {
    let mut b = bytes.to_vec();
    if let Some((from, to)) = change {
        let r = model_range(&b);
        let pat = from.to_bits().to_le_bytes();
        let at = b[r.clone()]
            .windows(8)
            .position(|w| w == pat)
            .unwrap_or_else(|| panic!("{from} not in the model bytes"))
            + r.start;
        let again = b[at + 8..r.end].windows(8).any(|w| w == pat);
        assert!(!again, "{from} occurs more than once in the model bytes");
        b[at..at + 8].copy_from_slice(&to.to_bits().to_le_bytes());
    }
    let n = b.len() - 32;
    let sum = sha2::Sha256::digest(&b[..n]);
    b[n..].copy_from_slice(&sum);
    b
}

/// Load `bytes` into a fresh initialised instance made by `fresh`: Ok, or the
/// logged error.
fn load(fresh: &dyn Fn() -> Slave<'static>, bytes: &[u8]) -> Result<(), String> {
    let s = fresh();
    s.restore_state(bytes).map_err(|e| {
        format!(
            "{e} / {}",
            s.sink
                .all()
                .iter()
                .map(|r| r.message.clone())
                .collect::<Vec<_>>()
                .join(" | ")
        )
    })
}

fn init(s: &Slave) {
    unsafe {
        assert_eq!(
            (s.api.setup_experiment.unwrap())(s.c, 0, 0.0, 0.0, 0, 0.0),
            0
        );
        assert_eq!((s.api.enter_initialization_mode.unwrap())(s.c), 0);
        assert_eq!(
            (s.api.exit_initialization_mode.unwrap())(s.c),
            0,
            "{:?}",
            s.sink.all()
        );
    }
}

/// Run `f` on the in-process functions and on the packaged .so of `M`.
fn with_both<M: CoSimModel>(dir: &str, f: impl Fn(&'static Fmi2Api)) {
    let inproc: &'static Fmi2Api = Box::leak(Box::new(Fmi2Api::in_process::<M>()));
    f(inproc);
    let so = common::extracted_model_so(M::MODEL_NAME, dir);
    let lib = Box::leak(Box::new(unsafe { Fmi2Api::load(&so) }.unwrap()));
    f(&lib.api);
}

/// Each mutation must be refused with a message containing its needle.
fn expect_refused(
    fresh: &dyn Fn() -> Slave<'static>,
    bytes: &[u8],
    cases: &[(&str, f64, f64, &str)],
) -> usize {
    load(fresh, &resealed(bytes, None)).expect("the untouched state, re-sealed, loads");
    for (what, from, to, needle) in cases {
        let e = load(fresh, &resealed(bytes, Some((*from, *to))))
            .err()
            .unwrap_or_else(|| panic!("{what}: {from} -> {to} was accepted"));
        assert!(e.contains(needle), "{what}: `{needle}` not in: {e}");
        println!("{what}: refused: {}", e.lines().next().unwrap_or(""));
    }
    cases.len()
}

/// ElektRail's landing mode: a logged platform pitch of 2 rad (declared
/// ±π/2; inside the old ±1e9), a logged headwind of 150 m/s (declared ±100),
/// a logged step 0.0123 s → 0.0124 s in the middle (the next step no longer
/// starts where it ended) and at the end (the log no longer adds up to the
/// restored time).
#[test]
fn landing_mode_log_is_held_to_the_declared_bounds_and_the_clock() {
    with_both::<ElektRail>("restored-landing", |api| {
        let fresh = || {
            let s = common::slave::<ElektRail>(api);
            s.set("operation", &Value::Integer(3)).unwrap();
            init(&s);
            s
        };
        let s = fresh();
        let mut t = 0.0;
        for k in 0..40 {
            // distinctive values, one step each
            let pitch = if k == 10 { 0.654_321_9 } else { 0.01 };
            let headwind = if k == 12 { 7.654_321 } else { 3.0 };
            let h = match k {
                20 => 0.0123,
                39 => 0.0321,
                _ => 0.02,
            };
            s.set("uav.x", &Value::Real(-200.0 + 25.0 * t)).unwrap();
            s.set("uav.z", &Value::Real(6.0)).unwrap();
            s.set("uav.vx", &Value::Real(25.0)).unwrap();
            s.set("platform.pitch", &Value::Real(pitch)).unwrap();
            s.set("wind.headwind", &Value::Real(headwind)).unwrap();
            s.do_step(t, h).unwrap();
            t += h;
        }
        let bytes = s.serialize_state().unwrap();
        let n = expect_refused(
            &fresh,
            &bytes,
            &[
                ("logged platform.pitch", 0.654_321_9, 2.0, "platform.pitch"),
                ("logged wind.headwind", 7.654_321, 150.0, "wind.headwind"),
                (
                    "a middle step's h",
                    0.0123,
                    0.0124,
                    "step record 21 starts at",
                ),
                (
                    "the last step's h",
                    0.0321,
                    0.0322,
                    "the logged steps end at",
                ),
            ],
        );
        assert_eq!(n, 4);
    });
}

/// UavApproach: a logged tether force beyond its declared ±5e5 N, a logged
/// step changed in the middle and at the end.
#[test]
fn uav_approach_log_is_held_to_the_declared_bounds_and_the_clock() {
    with_both::<UavApproach>("restored-uav", |api| {
        let fresh = || {
            let s = common::slave::<UavApproach>(api);
            init(&s);
            s
        };
        let s = fresh();
        let mut t = 0.0;
        for k in 0..30 {
            let f = if k == 5 { 1234.567 } else { 0.0 };
            let h = match k {
                10 => 0.0123,
                29 => 0.0321,
                _ => 0.04,
            };
            s.set("tether.force_x", &Value::Real(f)).unwrap();
            s.do_step(t, h).unwrap();
            t += h;
        }
        let bytes = s.serialize_state().unwrap();
        expect_refused(
            &fresh,
            &bytes,
            &[
                ("logged tether.force_x", 1234.567, 6e5, "tether.force_x"),
                (
                    "a middle step's h",
                    0.0123,
                    0.0124,
                    "step record 11 starts at",
                ),
                (
                    "the last step's h",
                    0.0321,
                    0.0322,
                    "the logged steps end at",
                ),
            ],
        );
    });
}

/// PlatformMotion: the time the model sampled its outputs at is not the
/// restored clock.
#[test]
fn platform_motion_time_is_the_clock() {
    with_both::<PlatformMotion>("restored-pm", |api| {
        let fresh = || {
            let s = common::slave::<PlatformMotion>(api);
            s.set("sea.t_start", &Value::Real(37.5)).unwrap();
            init(&s);
            s
        };
        let s = fresh();
        s.do_step(0.0, 1.234_567).unwrap();
        let bytes = s.serialize_state().unwrap();
        // the model's copy of the time (the header's is outside the model bytes)
        expect_refused(
            &fresh,
            &bytes,
            &[(
                "sampled time",
                1.234_567,
                1.5,
                "PlatformMotion state: sampled at",
            )],
        );
    });
}

/// Issue 13 leftovers (fix, item 8): ElektRail's operations 1 (landing) and
/// 2 (take-off) — a state whose run is at another time than the restored
/// clock is refused (was accepted: only the landing mode checked its log
/// against the clock); the run's time changed from 0.1234567 s to 0.2 s.
#[test]
fn elektrail_run_time_is_the_clock() {
    for operation in [1, 2] {
        with_both::<ElektRail>(&format!("restored-op{operation}"), |api| {
            let fresh = || {
                let s = common::slave::<ElektRail>(api);
                s.set("operation", &Value::Integer(operation)).unwrap();
                init(&s);
                s
            };
            let s = fresh();
            s.do_step(0.0, 0.123_456_7).unwrap();
            let bytes = s.serialize_state().unwrap();
            let needle = format!("operation {operation}: the run is at t = 0.2 s");
            expect_refused(
                &fresh,
                &bytes,
                &[("the run's time", 0.123_456_7, 0.2, needle.as_str())],
            );
        });
    }
}
