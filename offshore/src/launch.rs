//! Take-off on the moving deck (issue 13, item 7): carriage and aircraft
//! accelerate together (BLLS stroke, motor, thrust; `elektrail_model::Run`
//! with the deck kinematics where the carriage is), the aircraft leaves at
//! the take-off *airspeed* and climbs out under its autopilot; the empty
//! carriage decelerates and must stop on the rail.
//!
//! The carriage model lifts the aircraft off when its rail-relative speed
//! reaches v_sync. For an airspeed of `airspeed_ref` the target is set at
//! the start from the headwind there and the deck's along-rail velocity:
//! v_sync = V_ref − headwind − v_deck; the record gives the airspeed actually
//! reached at release (the deck and the wind move during the ~1.5 s roll).
//!
//! Lift: on the carriage the aircraft's lift is the carriage model's
//! (the paper's C_l,uav = 1.5, 2.66 W at 25 m/s, which unloads the rail's
//! normal force; the record's `hold_down_n` is the excess over the weight,
//! [`crate::hold_down`]). At lift-off the free aircraft takes over with its
//! trimmed AP2 polar at the cradle attitude (C_L ≈ 0.5, lift ≈ W): the lift
//! steps down at release. That step is the inconsistency of the paper's
//! C_l,uav with any polar of the aircraft (it exceeds C_L,max); it is stated,
//! not reconciled.

use std::collections::BTreeMap;

use elektrail_aircraft::{Aircraft, AircraftState, Wind};
use elektrail_model::run::{Inputs, Operation, Run, RunConfig, RunPhase};
use elektrail_model::{Environment, Tolerances as OdeTolerances};
use nalgebra::Vector3;
use serde::Serialize;

use crate::criteria::margin;
use crate::error::{check, OffshoreError};
use crate::fixed::fixed_ground;
use crate::interface::InterfaceConfig;
use crate::landing::Platform;
use crate::record::{Outcome, TracePhase, TraceRow};
use crate::scenario::{ApproachSetup, Coupling, Seeds};

/// Everything one take-off needs besides its seed. Read back by
/// [`crate::replay`] as [`crate::LandingInputs`] is (missing fields take
/// their defaults, unknown fields are errors, then [`LaunchInputs::validate`]).
#[derive(Clone, Debug, PartialEq, Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LaunchInputs {
    /// Carriage + BLLS parameters (Tables 4–7).
    pub params: elektrail_model::Parameters,
    /// Sea state and platform; `None` = fixed ground.
    pub sea: Option<wave_motion::PlatformMotionConfig>,
    /// Sea-state time of the take-off's t = 0 (the BLLS release) [s], ≥ 0.
    pub t_sea_start_s: f64,
    pub wind: elektrail_aircraft::WindConfig,
    /// The aircraft and its autopilot (airspeed_ref = take-off airspeed,
    /// climb_rate = climb-out); the dispersion is not used.
    pub approach: ApproachSetup,
    /// Interface geometry (height of the aircraft's reference point above the
    /// rail, cradle pitch).
    pub interface: InterfaceConfig,
    /// How long the climb is followed for the clearances [s]. Default 5 s.
    pub climb_s: f64,
    /// Required clearance of the aircraft's reference point above the deck's
    /// end (rail level) and the sea [m] (the margins' reference). Assumed
    /// 0.5 m (the reference point rides `interface.height_m` = 1 m above the
    /// rail; no AP3 geometry below it is modelled).
    pub clearance_min_m: f64,
    /// Rail length [m]; `None` = this model's fixed-ground system length (eq. 30).
    pub rail_length_m: Option<f64>,
    /// x_br,i [m]; `None` = the model's default.
    pub x_br_i: Option<f64>,
    pub coupling: Coupling,
}

impl Default for LaunchInputs {
    fn default() -> Self {
        Self {
            params: elektrail_model::Parameters::default(),
            sea: None,
            t_sea_start_s: 0.0,
            wind: elektrail_aircraft::WindConfig::default(),
            approach: ApproachSetup::default(),
            interface: InterfaceConfig::default(),
            climb_s: 5.0,
            clearance_min_m: 0.5,
            rail_length_m: None,
            x_br_i: None,
            coupling: Coupling::default(),
        }
    }
}

impl LaunchInputs {
    /// Check everything (errors name the field and the allowed range).
    pub fn validate(&self) -> Result<(), OffshoreError> {
        self.params.validate().map_err(|e| {
            OffshoreError::input(&format!("params.{}", e.field), e.value, &e.allowed)
        })?;
        check(
            "t_sea_start_s",
            self.t_sea_start_s,
            0.0,
            1e6,
            false,
            "[0, 1e6] s",
        )?;
        if let Some(s) = &self.sea {
            crate::scenario::validate_sea(s)?;
        }
        self.wind
            .validate()
            .map_err(|e| OffshoreError::Aircraft(format!("wind: {e}")))?;
        self.approach
            .aircraft
            .validate()
            .map_err(OffshoreError::aircraft)?;
        self.approach
            .autopilot
            .validate(&self.approach.aircraft)
            .map_err(OffshoreError::aircraft)?;
        self.interface.validate()?;
        check("climb_s", self.climb_s, 0.5, 60.0, false, "[0.5, 60] s")?;
        check(
            "clearance_min_m",
            self.clearance_min_m,
            0.0,
            100.0,
            true,
            "(0, 100] m",
        )?;
        crate::scenario::check_rail_and_coupling(
            &self.params,
            self.rail_length_m,
            self.x_br_i,
            &self.coupling,
            &self.coupling.launch_steps(self.climb_s),
            self.sea.as_ref(),
        )
    }
}

/// The record of one take-off (the landing record's shape).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LaunchRecord {
    pub result: Outcome,
    /// First criterion to fail, in time order (a key of `margins`).
    pub first_failed: Option<String>,
    /// (limit − value)/limit for the accelerations, cord and rail;
    /// (value − required)/required for the airspeed at release (required
    /// 1.1 × stall) and the clearances (required `clearance_min_m`). ≥ 0 holds.
    pub margins: BTreeMap<String, f64>,
    /// Release (lift-off) time [s], `None`: never lifted off.
    pub release_time_s: Option<f64>,
    /// Airspeed at release [m/s].
    pub release_airspeed_m_s: f64,
    /// Ground speed along the rail at release, frame A [m/s].
    pub release_ground_speed_m_s: f64,
    /// Deck (rail) pitch at release, aircraft convention (nose up > 0) [rad].
    pub deck_pitch_at_release_rad: f64,
    /// Its rate [rad/s].
    pub deck_pitch_rate_at_release_rad_s: f64,
    /// Flight-path angle of the ground velocity to the horizon at release [rad].
    pub flight_path_angle_rad: f64,
    /// Smallest height above the deck's end point over the climb [m].
    pub min_clearance_deck_end_m: f64,
    /// Smallest height above the sea surface over the climb [m].
    pub min_clearance_sea_m: f64,
    /// Largest along-rail acceleration with the UAV on [m/s²].
    pub peak_uav_accel_m_s2: f64,
    /// Largest along-rail acceleration of the empty carriage [m/s²].
    pub peak_carriage_accel_m_s2: f64,
    pub peak_cord_strain: f64,
    pub stop_x_m: f64,
    pub rail_length_m: f64,
    /// Largest lift in excess of the weight while the UAV is on [N]
    /// ([`crate::hold_down`]).
    pub hold_down_n: f64,
    /// Rail-relative target speed of the roll [m/s].
    pub v_sync_m_s: f64,
    pub seed: u64,
    pub seeds: Seeds,
    pub inputs: LaunchInputs,
}

/// One take-off.
pub fn launch(inputs: &LaunchInputs, seed: u64) -> Result<LaunchRecord, OffshoreError> {
    simulate(inputs, seed, false, None).map(|(r, _)| r)
}

/// One take-off with its time series (the same computation as [`launch`]).
pub fn launch_with_trace(
    inputs: &LaunchInputs,
    seed: u64,
) -> Result<(LaunchRecord, Vec<TraceRow>), OffshoreError> {
    simulate(inputs, seed, true, None)
}

/// What a take-off's wind did, for the tests: after each step its end time
/// and the wind's clock ([`Wind::time`]), each climb-out step's span, the
/// aircraft's position at its start and the air it held, and the wind at
/// the end.
#[derive(Default)]
struct AirLog {
    clock: Vec<(f64, f64)>,
    climb: Vec<(f64, f64, Vector3<f64>, Vector3<f64>)>,
    wind: Option<Wind>,
}

fn simulate(
    inp: &LaunchInputs,
    seed: u64,
    want_trace: bool,
    mut air_log: Option<&mut AirLog>,
) -> Result<(LaunchRecord, Vec<TraceRow>), OffshoreError> {
    inp.validate()?;
    let seeds = Seeds::split(seed);
    let p = &inp.params;
    let c = inp.coupling;
    let fg = fixed_ground(p)?;
    let x_br_i = inp.x_br_i.unwrap_or(fg.x_br_i);
    let rail_length = inp.rail_length_m.unwrap_or(fg.system_length_m);
    let mut plat = Platform::new(
        inp.sea.as_ref(),
        &seeds,
        inp.t_sea_start_s,
        c.deck_node_s,
        fg.x_capture,
        inp.interface.height_m,
    )?;
    let ap = &inp.approach.autopilot;
    let acp = &inp.approach.aircraft;
    let cradle_pitch = match inp.interface.cradle_pitch_rad {
        Some(v) => v,
        None => crate::landing::trimmed_capture_pitch(acp, ap)?,
    };
    let mut wind = Wind::new(
        crate::landing::wind_config(&inp.wind, inp.sea.as_ref(), inp.interface.height_m),
        seeds.turbulence,
    )
    .map_err(OffshoreError::aircraft)?;
    // target: take-off airspeed from the headwind and deck velocity at the start
    let (_, d0) = plat.at(0.0, fg.x_start, 0.0);
    let w0 = wind.velocity_at(0.0, &Vector3::new(d0.pos[0], d0.pos[1], d0.pos[2]));
    let v_sync = (ap.airspeed_ref + w0.x - d0.vel[0]).clamp(5.0, 60.0);
    let mut params = p.clone();
    params.v_sync = v_sync;
    let cfg = RunConfig {
        params,
        operation: Operation::Takeoff,
        x_br_i,
        tol: OdeTolerances {
            rtol: c.rtol,
            atol: c.rtol,
            h_max: c.dt_rail_s,
            ..OdeTolerances::default()
        },
    };
    let mut run = Run::new(cfg).map_err(OffshoreError::model)?;
    run.carry_step = true;
    let mut trace = Vec::new();
    let mut t = 0.0f64;
    let h_rail = c.launch_rail_step();
    let mut ac: Option<Aircraft> = None;
    let mut release: Option<(f64, AircraftState, f64, f64)> = None; // t, state, pitch, rate
    let (mut peak_uav, mut peak_car) = (0.0f64, 0.0f64);
    let mut hold_down = 0.0f64;
    let (mut t_uav_over, mut t_car_over, mut t_rail_over) = (None, None, None);
    let mut peak_strain = p.e_i;
    let (mut clear_end, mut clear_sea) = (f64::INFINITY, f64::INFINITY);
    let mut t_clear_end = None;
    let mut t_clear_sea = None;
    let z_msl =
        crate::landing::origin_height_m(&inp.wind, inp.sea.as_ref(), inp.interface.height_m);
    // bounded by the simulated time (a take-off still going at t_max_s is
    // recorded as failed `time_limit`) and the work guard below
    let mut steps = 0usize;
    let mut out_of_time = false;
    loop {
        steps += 1;
        let carriage_done = run.is_finished();
        let climb_done = release.as_ref().is_some_and(|r| t > r.0 + inp.climb_s);
        if carriage_done && (climb_done || release.is_none()) {
            break;
        }
        if t > c.t_max_s {
            out_of_time = true;
            break;
        }
        let h = if ac.is_some() { c.dt_s } else { h_rail };
        // the bound of the work whatever the schedule does (validate refuses
        // a coupling that asks for more: Coupling::launch_steps)
        if steps as f64 > crate::scenario::MAX_COUPLING_STEPS + 10.0 {
            let span = inp.climb_s.max(crate::scenario::STOP_SPAN_S);
            if let Some(tr) = release.as_ref().map(|r| r.0).filter(|tr| t > tr + span) {
                // the empty carriage ran past the flight's counted span
                return Err(crate::scenario::steps_beyond_the_stop_span(
                    "dt_s",
                    steps,
                    t,
                    h,
                    "the lift-off",
                    t - tr,
                    span,
                    (run.y[0], run.y[1]),
                ));
            }
            return Err(crate::scenario::too_many_steps(steps, t, h));
        }
        let t1 = t + h;
        // the air through which the aircraft on the carriage moves at the
        // step's midpoint [m/s] and its height [m] (frame A), for the roll's
        // turbulence samples
        let mut on_carriage = (0.0, 0.0);
        // carriage (inputs at the step's midpoint; the air as the landing's
        // carriage reads it: the wind on the take-off's clock, advanced to t)
        if !run.is_finished() {
            let tm = t + 0.5 * h;
            let (_, dm) = plat.at(tm, run.y[0] + 0.5 * h * run.y[1], run.y[1]);
            let w = wind.velocity_at(tm, &Vector3::new(dm.pos[0], dm.pos[1], dm.pos[2]));
            on_carriage = (
                (Vector3::new(dm.vel[0], dm.vel[1], dm.vel[2]) - w).norm(),
                dm.pos[2],
            );
            let inputs = Inputs {
                env: Environment {
                    pitch: dm.rail.pitch_rad,
                    accel_along: dm.rail.accel_along,
                    accel_normal: dm.rail.accel_normal,
                    headwind: -w.x,
                },
                ..Inputs::default()
            };
            let on_before = run.uav_attached;
            run.peak_abs_accel = 0.0;
            run.advance(t1, &inputs).map_err(OffshoreError::model)?;
            hold_down = hold_down.max(crate::hold_down::hold_down_n(&run, &inputs));
            let step_peak = run.peak_abs_accel + dm.rail.accel_along.abs();
            if on_before {
                peak_uav = peak_uav.max(step_peak);
                if step_peak > p.a_max_uav * (1.0 + 1e-12) && t_uav_over.is_none() {
                    t_uav_over = Some(t1);
                }
            } else {
                peak_car = peak_car.max(step_peak);
                if step_peak > p.a_max_carriage * (1.0 + 1e-12) && t_car_over.is_none() {
                    t_car_over = Some(t1);
                }
            }
            peak_strain = peak_strain.max(run.outputs(&inputs).strain);
            if run.y[0] > rail_length && t_rail_over.is_none() {
                t_rail_over = Some(t1);
            }
            if on_before && !run.uav_attached && release.is_none() {
                // lift-off inside this step: the aircraft leaves with the interface
                let t_rel = run
                    .switches
                    .iter()
                    .rev()
                    .find(|s| s.1 == RunPhase::Cruise)
                    .map_or(t1, |s| s.0);
                // lift-off at v_sync (TargetSpeed), or on meeting the waiting
                // trolley at v_sync (the tie of the default rail)
                let v_rel = run.cfg.params.v_sync;
                let x_rel = if run.phase == RunPhase::Cruise {
                    run.y[0] - v_rel * (run.t - t_rel)
                } else {
                    x_br_i
                };
                let (_, dk) = plat.at(t_rel, x_rel, v_rel);
                let pos = Vector3::new(dk.pos[0], dk.pos[1], dk.pos[2]);
                let vel = Vector3::new(dk.vel[0], dk.vel[1], dk.vel[2]);
                let wr = wind.velocity_at(t_rel, &pos);
                let mut s = AircraftState::at(t_rel, pos, vel);
                let va = vel - wr;
                let gamma = va.z.atan2(va.x.hypot(va.y));
                s.alpha = (cradle_pitch - dk.rail.pitch_rad - gamma).clamp(-0.45, 0.45);
                s.thrust = p.thrust.clamp(acp.thrust_min, acp.thrust_max);
                let a = Aircraft::from_release(acp.clone(), ap.clone(), s.clone(), &wr)
                    .map_err(OffshoreError::Refused)?;
                release = Some((
                    t_rel,
                    a.state().clone(),
                    -dk.rail.pitch_rad,
                    -dk.rail.pitch_rate_rad_s,
                ));
                ac = Some(a);
            }
        }
        // aircraft climb-out: the landing's step of a free aircraft (the wind
        // advanced to t1 on the take-off's clock, the turbulence's mean over
        // the step held; crate::approach)
        if let Some(a) = ac.as_mut() {
            let pos = a.state().pos;
            let w = crate::approach::advance_aircraft(a, &mut wind, t, h, &Vector3::zeros())?;
            if let Some(log) = air_log.as_deref_mut() {
                log.climb.push((t, t1, pos, w));
            }
            let s = a.state();
            // deck end point, rail level
            let m = plat.sampler.rigid(t1);
            let end = plat.point(&m, rail_length, 0.0);
            if s.pos.x >= end.pos[0] {
                let cl = s.pos.z - end.pos[2];
                if cl < clear_end {
                    clear_end = cl;
                    if cl < inp.clearance_min_m && t_clear_end.is_none() {
                        t_clear_end = Some(t1);
                    }
                }
            }
            let eta = plat.sampler.motion().map_or(0.0, |mo| {
                mo.wave_field()
                    .elevation_at(s.pos.x, s.pos.y, plat.sampler.sea_time(t1))
            });
            let cs = s.pos.z + z_msl - eta;
            if cs < clear_sea {
                clear_sea = cs;
                if cs < inp.clearance_min_m && t_clear_sea.is_none() {
                    t_clear_sea = Some(t1);
                }
            }
        } else {
            // the roll: the wind on the same clock, its samples drawn at the
            // airspeed of the aircraft on the carriage
            wind.advance_to(t1, on_carriage.0, on_carriage.1)
                .map_err(OffshoreError::Refused)?;
        }
        if let Some(log) = air_log.as_deref_mut() {
            log.clock.push((t1, wind.time()));
        }
        t = t1;
        if want_trace {
            let (_, dk) = plat.at(t, run.y[0], run.y[1]);
            let s = match &ac {
                Some(a) => a.state().clone(),
                None => AircraftState::at(
                    t,
                    Vector3::new(dk.pos[0], dk.pos[1], dk.pos[2]),
                    Vector3::new(dk.vel[0], dk.vel[1], dk.vel[2]),
                ),
            };
            trace.push(TraceRow {
                t_s: t,
                uav_x_m: s.pos.x,
                uav_y_m: s.pos.y,
                uav_z_m: s.pos.z,
                uav_vx_m_s: s.vel.x,
                uav_vz_m_s: s.vel.z,
                carriage_x_m: run.y[0],
                carriage_v_m_s: run.y[1],
                interface_x_m: dk.pos[0],
                interface_z_m: dk.pos[2],
                interface_vz_m_s: dk.vel[2],
                deck_pitch_rad: dk.rail.pitch_rad,
                dx_m: s.pos.x - dk.pos[0],
                dvx_m_s: s.vel.x - dk.vel[0],
                dz_m: s.pos.z - dk.pos[2],
                sink_rate_m_s: -(s.vel.z - dk.vel[2]),
                phase: if ac.is_some() {
                    TracePhase::Climb
                } else {
                    TracePhase::TakeoffRoll
                },
            });
        }
    }
    if run.phase == RunPhase::Stopped && run.y[0] > x_br_i {
        let e = elektrail_model::cord::x_e(run.y[0] - x_br_i) / p.bls_dec.b0;
        peak_strain = peak_strain.max(e);
    }
    let v_req = 1.1 * acp.v_stall();
    let (rel_air, rel_gs, gamma) = match &release {
        Some((_, s, _, _)) => (s.airspeed, s.vel.x, s.vel.z.atan2(s.vel.x.hypot(s.vel.y))),
        None => (0.0, 0.0, 0.0),
    };
    let cmin = inp.clearance_min_m;
    let mut margins = BTreeMap::new();
    margins.insert("release_airspeed_m_s".into(), (rel_air - v_req) / v_req);
    margins.insert(
        "clearance_deck_end_m".into(),
        (clear_end.min(1e3) - cmin) / cmin,
    );
    margins.insert("clearance_sea_m".into(), (clear_sea.min(1e3) - cmin) / cmin);
    margins.insert("stop_x_m".into(), margin(run.y[0], rail_length));
    margins.insert("uav_accel_m_s2".into(), margin(peak_uav, p.a_max_uav));
    margins.insert(
        "carriage_accel_m_s2".into(),
        margin(peak_car, p.a_max_carriage),
    );
    margins.insert("cord_strain".into(), margin(peak_strain, p.e_max));
    let mut fails: Vec<(f64, &str)> = Vec::new();
    match &release {
        // (no lift-off by t_max_s: `time_limit` below)
        None if !out_of_time => fails.push((t, "release_airspeed_m_s")),
        Some((tr, _, _, _)) if rel_air < v_req => fails.push((*tr, "release_airspeed_m_s")),
        _ => {}
    }
    if run.takeoff_overrun {
        fails.push((t, "stop_x_m"));
    }
    for (tt, k) in [
        (t_uav_over, "uav_accel_m_s2"),
        (t_car_over, "carriage_accel_m_s2"),
        (t_rail_over, "stop_x_m"),
        (t_clear_end, "clearance_deck_end_m"),
        (t_clear_sea, "clearance_sea_m"),
    ] {
        if let Some(tt) = tt {
            fails.push((tt, k));
        }
    }
    if peak_strain > p.e_max * (1.0 + 1e-12) || run.phase == RunPhase::Failed {
        fails.push((t, "cord_strain"));
    } else if !run.is_finished() && !out_of_time {
        fails.push((t, "stop_x_m"));
    }
    // the simulated time ran out before the carriage stopped and the climb
    // was followed for climb_s (last: a criterion failed by then comes first)
    if out_of_time {
        fails.push((t, crate::criteria::Criterion::TimeLimit.key()));
    }
    if let Some(log) = air_log {
        log.wind = Some(wind);
    }
    fails.sort_by(|a, b| a.0.total_cmp(&b.0));
    let first_failed = fails.first().map(|f| f.1.to_string());
    let record = LaunchRecord {
        result: if first_failed.is_none() {
            Outcome::Success
        } else {
            Outcome::Failed
        },
        first_failed,
        margins,
        release_time_s: release.as_ref().map(|r| r.0),
        release_airspeed_m_s: rel_air,
        release_ground_speed_m_s: rel_gs,
        deck_pitch_at_release_rad: release.as_ref().map_or(0.0, |r| r.2),
        deck_pitch_rate_at_release_rad_s: release.as_ref().map_or(0.0, |r| r.3),
        flight_path_angle_rad: gamma,
        min_clearance_deck_end_m: clear_end,
        min_clearance_sea_m: clear_sea,
        peak_uav_accel_m_s2: peak_uav,
        peak_carriage_accel_m_s2: peak_car,
        peak_cord_strain: peak_strain,
        stop_x_m: run.y[0],
        rail_length_m: rail_length,
        hold_down_n: hold_down,
        v_sync_m_s: v_sync,
        seed,
        seeds,
        inputs: inp.clone(),
    };
    Ok((record, trace))
}

#[cfg(test)]
mod tests {
    use super::*;
    use elektrail_aircraft::DrydenConfig;
    use wave_motion::{PlatformMotionConfig, PlatformPreset};

    /// A turbulent take-off from a semi-submersible's pitching deck (Hs 2 m,
    /// W20 8 m/s headwind, Dryden; the case of offshore/tests/launch.rs).
    fn windy(dt_s: f64) -> LaunchInputs {
        let mut s = PlatformMotionConfig::preset(2.0, 8.0, PlatformPreset::SemiSub, 0).unwrap();
        s.rail.x_m = 0.0;
        s.rail.z_m = 5.0;
        let mut i = LaunchInputs {
            sea: Some(s),
            wind: elektrail_aircraft::WindConfig {
                turbulence: Some(DrydenConfig::default()),
                ..elektrail_aircraft::WindConfig::steady(8.0, 0.0)
            },
            climb_s: 1.0,
            ..LaunchInputs::default()
        };
        i.params.a_max_uav = 5.2 * 9.81;
        i.x_br_i = Some(elektrail_model::run::default_x_br_i(&i.params).unwrap() + 2.0);
        i.rail_length_m = Some(30.0);
        i.coupling.dt_s = dt_s;
        i
    }

    /// Review 7 F3: the take-off's turbulence is read on the take-off's
    /// clock. The wind is advanced with every step (roll and climb-out) to
    /// the step's end, and each climb-out step holds the turbulence's mean
    /// over that step of the take-off's time, as the landing's aircraft
    /// does — so at dt_s 5 ms the air changes from step to step instead of
    /// holding one 20 ms grid sample (the former climb-out advanced the wind
    /// from its own t = 0 at lift-off and read the newest sample).
    #[test]
    fn the_climb_out_reads_the_turbulence_on_the_take_offs_clock() {
        for dt_s in [0.02, 0.005] {
            let mut log = AirLog::default();
            let (r, trace) = simulate(&windy(dt_s), 3, true, Some(&mut log)).unwrap();
            assert!(r.release_time_s.is_some(), "lift-off");
            assert!(!log.climb.is_empty());
            // the wind's clock is the take-off's after every step
            assert_eq!(log.clock.len(), trace.len());
            for ((t1, tw), row) in log.clock.iter().zip(&trace) {
                assert_eq!(t1.to_bits(), row.t_s.to_bits());
                assert_eq!(
                    tw.to_bits(),
                    t1.to_bits(),
                    "wind at {tw} s, take-off at {t1} s"
                );
            }
            let wind = log.wind.as_ref().unwrap();
            let t_end = trace.last().unwrap().t_s;
            assert_eq!(wind.time(), t_end);
            // each climb step [t, t1] holds the air of the wind at the
            // take-off's time: the turbulence's mean over [t, t1] (steps
            // within the samples the wind still keeps, 1 s back)
            let mut turb = Vec::new();
            for (t, t1, pos, w) in &log.climb {
                if *t < t_end - 0.9 {
                    continue;
                }
                assert_eq!(
                    *w,
                    wind.velocity_over(*t, *t1, pos),
                    "climb step [{t}, {t1}] s"
                );
                // the turbulence part of the held air
                let mean = wind.velocity_over(*t, *t1, pos) - wind.turbulence_mean(*t, *t1);
                turb.push(w - mean);
            }
            assert!(
                turb.len() as f64 >= 0.8 / dt_s,
                "{} steps checked",
                turb.len()
            );
            // the held turbulence changes from every step to the next (at
            // 5 ms it was a 20 ms staircase: three of four steps repeated)
            let repeated = turb.windows(2).filter(|p| p[0] == p[1]).count();
            assert_eq!(repeated, 0, "steps holding the previous step's turbulence");
        }
    }
}
