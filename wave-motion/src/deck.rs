//! Kinematics of a point on the deck and of the rail through it.
//!
//! Rigid body, small angles, linear (first order in the motion amplitudes):
//! a deck point at body position r = (x, y, z) [m] relative to the motion
//! reference point moves by u = ξ + θ × r, with ξ = (surge, sway, heave) [m] and
//! θ = (roll, pitch, yaw) [rad]:
//!
//! * u_x = surge + pitch·z − yaw·y
//! * u_y = sway + yaw·x − roll·z
//! * u_z = heave + roll·y − pitch·x
//!
//! and likewise for velocity and acceleration. Components are in the
//! earth-fixed frame aligned with the platform's mean axes (to first order the
//! same as body axes).
//!
//! **Rail axes.** The rail runs along x_r = (cos ψ, sin ψ, 0) on the deck, ψ =
//! `axis_heading_rad` anticlockwise from body x; y_r = z × x_r (lateral) and
//! z_r = z (deck normal). The rail's *pitch* is its right-handed rotation about
//! y_r, `θ_r = pitch cos ψ − roll sin ψ` — equal to the platform pitch for a
//! rail along body x — so **positive rail pitch lowers the +along end**; the
//! rail's inclination above horizontal of the +along end is −θ_r.
//!
//! **Gravity is excluded** from `accel_along`, `accel_lateral`, `accel_normal`:
//! they are the kinematic acceleration of the rail point projected on the
//! (mean) rail axes (`deck.accel_along`, `deck.accel_normal` inputs of the
//! carriage model). A model that needs the weight component adds it with the
//! pitch: in rail axes gravity is (+g sin θ_r, −g sin φ_r, −g cos θ_r cos φ_r)
//! ([`RailKinematics::gravity_in_rail_axes`]); an accelerometer on the rail
//! would read acceleration minus gravity ([`RailKinematics::specific_force`]).

use crate::error::{check, in_range, Result};
use crate::fmath;

/// Where the rail is and which way it points.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RailConfig {
    /// Rail reference point x in body axes [m] (forward of the motion reference point).
    pub x_m: f64,
    /// Rail reference point y [m] (to port).
    pub y_m: f64,
    /// Rail reference point z [m] (above the motion reference point, e.g. deck height above waterline).
    pub z_m: f64,
    /// Rail axis heading ψ on the deck [rad], anticlockwise from body x.
    pub axis_heading_rad: f64,
}

impl RailConfig {
    /// Check that every field is finite.
    pub fn validate(&self) -> Result<()> {
        check("rail_x_m", self.x_m, "finite rail_x_m", true)?;
        check("rail_y_m", self.y_m, "finite rail_y_m", true)?;
        check("rail_z_m", self.z_m, "finite rail_z_m", true)?;
        // one turn either way: beyond, the portable sin/cos's argument
        // reduction loses the angle (1e300 rad gave |sin| > 1, review 5 F2)
        in_range(
            "rail_axis_heading_rad",
            self.axis_heading_rad,
            -std::f64::consts::TAU,
            std::f64::consts::TAU,
            "-2π <= rail_axis_heading_rad <= 2π",
        )?;
        Ok(())
    }
}

/// Rigid-body motion of the platform at one instant: index by [`crate::Dof`]
/// (surge, sway, heave [m, m/s, m/s²]; roll, pitch, yaw [rad, rad/s, rad/s²]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RigidMotion {
    /// Displacements.
    pub disp: [f64; 6],
    /// Velocities.
    pub vel: [f64; 6],
    /// Accelerations.
    pub acc: [f64; 6],
}

/// Motion of the rail reference point and the rail's attitude.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RailKinematics {
    /// Displacement (x, y, z) [m].
    pub displacement_m: [f64; 3],
    /// Velocity (x, y, z) [m/s].
    pub velocity_m_s: [f64; 3],
    /// Acceleration (x, y, z) [m/s²], kinematic (gravity excluded).
    pub acceleration_m_s2: [f64; 3],
    /// Rail pitch θ_r [rad] about the rail's lateral axis (positive: +along end down).
    pub pitch_rad: f64,
    /// dθ_r/dt [rad/s].
    pub pitch_rate_rad_s: f64,
    /// Rail roll φ_r [rad] about the rail axis.
    pub roll_rad: f64,
    /// Kinematic acceleration along the rail axis x_r [m/s²] (gravity excluded).
    pub accel_along: f64,
    /// Kinematic acceleration along y_r [m/s²] (gravity excluded).
    pub accel_lateral: f64,
    /// Kinematic acceleration along the deck normal z_r [m/s²] (gravity excluded).
    pub accel_normal: f64,
}

fn point(v: &[f64; 6], r: (f64, f64, f64)) -> [f64; 3] {
    let (x, y, z) = r;
    [
        v[0] + v[4] * z - v[5] * y,
        v[1] + v[5] * x - v[3] * z,
        v[2] + v[3] * y - v[4] * x,
    ]
}

impl RailKinematics {
    /// Gravity (along, lateral, normal) [m/s²] in the instantaneous rail axes,
    /// for gravitational acceleration `g` [m/s²] (e.g. [`crate::G`]).
    pub fn gravity_in_rail_axes(&self, g: f64) -> [f64; 3] {
        let (st, ct) = fmath::sin_cos(self.pitch_rad);
        let (sp, cp) = fmath::sin_cos(self.roll_rad);
        [g * st, -g * sp, -g * ct * cp]
    }

    /// Specific force (what a rail-mounted accelerometer reads) = kinematic
    /// acceleration − gravity, in rail axes [m/s²]; ≈ (0, 0, +g) at rest.
    pub fn specific_force(&self, g: f64) -> [f64; 3] {
        let gr = self.gravity_in_rail_axes(g);
        [
            self.accel_along - gr[0],
            self.accel_lateral - gr[1],
            self.accel_normal - gr[2],
        ]
    }
}

/// Rail kinematics from the platform motion (linear, small angles).
pub fn rail_kinematics(rail: &RailConfig, m: &RigidMotion) -> RailKinematics {
    rail_kinematics_sc(rail, m, fmath::sin_cos(rail.axis_heading_rad))
}

/// [`rail_kinematics`] with `(sin ψ, cos ψ)` of the rail's axis heading
/// given: they must be `fmath::sin_cos(rail.axis_heading_rad)` (the same
/// values, so the same bits); for a caller that evaluates one rail many times.
pub fn rail_kinematics_sc(
    rail: &RailConfig,
    m: &RigidMotion,
    (s, c): (f64, f64),
) -> RailKinematics {
    let r = (rail.x_m, rail.y_m, rail.z_m);
    let d = point(&m.disp, r);
    let v = point(&m.vel, r);
    let a = point(&m.acc, r);
    RailKinematics {
        displacement_m: d,
        velocity_m_s: v,
        acceleration_m_s2: a,
        pitch_rad: m.disp[4] * c - m.disp[3] * s,
        pitch_rate_rad_s: m.vel[4] * c - m.vel[3] * s,
        roll_rad: m.disp[3] * c + m.disp[4] * s,
        accel_along: a[0] * c + a[1] * s,
        accel_lateral: -a[0] * s + a[1] * c,
        accel_normal: a[2],
    }
}
