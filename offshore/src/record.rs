//! One landing (or take-off), one record; and the optional time series.

use std::collections::BTreeMap;

use serde::Serialize;

use crate::criteria::Relative;
use crate::scenario::{LandingInputs, Seeds};

/// Outcome of a landing or take-off.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    Success,
    Failed,
}

/// The record of one landing (issue 13, item 6). SI units, names carry them.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LandingRecord {
    /// `success` when the aircraft was captured inside the window and the
    /// carriage stopped on the rail within every limit.
    pub result: Outcome,
    /// The first criterion to fail, in time order (a key of `margins`).
    pub first_failed: Option<String>,
    /// For every criterion, (tolerance − |value|)/tolerance: ≥ 0 holds. The
    /// capture criteria at the capture instant; for a wave-off at the instant
    /// the first criterion to fail (`first_failed`) first failed, so its
    /// margin is < 0 (the best instant of the window is `best_in_window`);
    /// −∞ if the window never opened.
    pub margins: BTreeMap<String, f64>,
    /// The relative quantities at the capture instant (`None`: no capture).
    pub at_capture: Option<Relative>,
    /// Those at the best instant of the window (same as `at_capture` when captured).
    pub best_in_window: Relative,
    /// Capture time [s] (landing time: 0 at the start of the approach).
    pub capture_time_s: Option<f64>,
    /// Start of the synchronisation window [s] (`None`: never synchronised).
    pub window_start_s: Option<f64>,
    /// How long every criterion held together inside the window [s].
    pub window_s: f64,
    /// The aircraft was not captured and climbed away.
    pub wave_off: bool,
    /// After a wave-off: the least height of the aircraft's capture point
    /// above the carriage's interface point (within 1 m along the track) or
    /// the rail under it, over 2 s of the climb-away [m] (< 0: contact;
    /// `None`: no wave-off). Conditional on the interface actuators being
    /// frozen at their window-end position (no wave-off actuator law is
    /// modelled); the clearance is sensitive to that assumption (by up to
    /// ≈ 0.5 m at barge Hs 4 m, docs/offshore-landing.md). See
    /// [`crate::landing`].
    pub wave_off_clearance_m: Option<f64>,
    /// Largest along-rail acceleration with the UAV on [m/s²] (bound: |ẍ| +
    /// |deck accel along|; 0 without capture).
    pub peak_uav_accel_m_s2: f64,
    /// Largest along-rail acceleration of the carriage without the UAV [m/s²].
    pub peak_carriage_accel_m_s2: f64,
    /// Largest cord strain of either BLLS [-].
    pub peak_cord_strain: f64,
    /// Where the carriage stopped, rail coordinate [m].
    pub stop_x_m: f64,
    /// Rail length used [m].
    pub rail_length_m: f64,
    /// Largest lift in excess of the weight while the UAV is on [N] (the force
    /// the interface must hold down; ≥ 0), from the carriage model's own UAV
    /// lift (the paper's C_l,uav = 1.5): see [`crate::hold_down`].
    pub hold_down_n: f64,
    /// BLLS release time [s].
    pub release_time_s: Option<f64>,
    /// The stroke's target speed: the aircraft's measured ground speed along
    /// the rail at the release decision [m/s].
    pub v_sync_m_s: f64,
    /// Work of the acceleration cords on the carriage during the stroke [J].
    pub blls_acc_work_j: f64,
    /// Work of all forces on carriage + trolley during the stroke [J]
    /// (work–energy: equals `stroke_kinetic_energy_j`).
    pub stroke_work_total_j: f64,
    /// ½ (m_c + m_bt) v_sync² [J]: the kinetic energy at the stroke's end.
    pub stroke_kinetic_energy_j: f64,
    /// Work of the deceleration cords (≤ 0) [J].
    pub blls_dec_work_j: f64,
    /// Tether force on the aircraft at capture (or at the window's end), along x [N].
    pub tether_force_x_n: f64,
    /// The seed and its streams.
    pub seed: u64,
    pub seeds: Seeds,
    /// The inputs that reproduce the record with `seed`.
    pub inputs: LandingInputs,
}

/// Phase of a landing/take-off time series.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum TracePhase {
    Approach,
    Stroke,
    Window,
    Cruise,
    Deceleration,
    Stopped,
    /// Take-off: the aircraft on the carriage.
    TakeoffRoll,
    /// Take-off: after release.
    Climb,
}

impl TracePhase {
    pub fn name(&self) -> &'static str {
        match self {
            TracePhase::Approach => "approach",
            TracePhase::Stroke => "stroke",
            TracePhase::Window => "window",
            TracePhase::Cruise => "cruise",
            TracePhase::Deceleration => "deceleration",
            TracePhase::Stopped => "stopped",
            TracePhase::TakeoffRoll => "takeoff_roll",
            TracePhase::Climb => "climb",
        }
    }
}

/// One row of the time series (frame A for the aircraft and the interface;
/// rail coordinates for the carriage).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TraceRow {
    pub t_s: f64,
    pub uav_x_m: f64,
    pub uav_y_m: f64,
    pub uav_z_m: f64,
    pub uav_vx_m_s: f64,
    pub uav_vz_m_s: f64,
    pub carriage_x_m: f64,
    pub carriage_v_m_s: f64,
    pub interface_x_m: f64,
    pub interface_z_m: f64,
    pub interface_vz_m_s: f64,
    pub deck_pitch_rad: f64,
    pub dx_m: f64,
    pub dvx_m_s: f64,
    pub dz_m: f64,
    pub sink_rate_m_s: f64,
    pub phase: TracePhase,
}

impl TraceRow {
    /// The deck was not sampled at this row: NaN for every column that
    /// depends on it (the interface, the deck pitch, the relative
    /// quantities, and the aircraft's when `riding` the interface).
    pub(crate) fn forget_deck(&mut self, riding: bool) {
        for v in [
            &mut self.interface_x_m,
            &mut self.interface_z_m,
            &mut self.interface_vz_m_s,
            &mut self.deck_pitch_rad,
            &mut self.dx_m,
            &mut self.dvx_m_s,
            &mut self.dz_m,
            &mut self.sink_rate_m_s,
        ] {
            *v = f64::NAN;
        }
        if riding {
            for v in [
                &mut self.uav_x_m,
                &mut self.uav_y_m,
                &mut self.uav_z_m,
                &mut self.uav_vx_m_s,
                &mut self.uav_vz_m_s,
            ] {
                *v = f64::NAN;
            }
        }
    }
}
