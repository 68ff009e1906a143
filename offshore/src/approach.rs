//! The aircraft's free flight on final, as the landing and UavApproach.fmu
//! both run it: the start (seeded wind, navigation sensor and initial
//! dispersion) and one coupling step of the free aircraft. One path:
//! [`crate::land`] calls these, and so does the FMU (fmu-export's
//! `UavApproach`), so an FMU stepped on the landing's grid reproduces the
//! landing's aircraft bit for bit.

use elektrail_aircraft::{Aircraft, NavSensor, Wind};
use nalgebra::Vector3;

use crate::error::OffshoreError;
use crate::scenario::{LandingInputs, Seeds};

/// The aircraft `distance_m` before the capture point with the dispersion of
/// `seeds.dispersion`, its wind (turbulence from `seeds.turbulence`, height
/// reference from [`crate::landing::origin_height_m`]) and its navigation
/// sensor (`seeds.nav`), at t = 0.
pub fn start(
    inp: &LandingInputs,
    seeds: &Seeds,
) -> Result<(Aircraft, Wind, NavSensor), OffshoreError> {
    let wind = Wind::new(
        crate::landing::wind_config(&inp.wind, inp.sea.as_ref(), inp.interface.height_m),
        seeds.turbulence,
    )
    .map_err(OffshoreError::aircraft)?;
    let nav = NavSensor::new(inp.nav, seeds.nav).map_err(OffshoreError::aircraft)?;
    let disp = inp
        .approach
        .dispersion
        .draw(seeds.dispersion)
        .map_err(OffshoreError::aircraft)?;
    let start = Vector3::new(-inp.approach.distance_m, 0.0, 0.0);
    let w0 = wind.velocity_at(0.0, &start);
    let ac = Aircraft::on_final(
        inp.approach.aircraft.clone(),
        inp.approach.autopilot.clone(),
        inp.approach.distance_m,
        &disp,
        &w0,
    )
    .map_err(|e| {
        // the configuration was validated: a missing trim is the drawn wind's
        if e.field == "mean_wind" {
            OffshoreError::Refused(e)
        } else {
            OffshoreError::aircraft(e)
        }
    })?;
    Ok((ac, wind, nav))
}

/// One coupling step `t → t + h` of a free aircraft: the turbulence is
/// advanced to `t + h` (its grid samples drawn at the aircraft's airspeed and
/// height at `t`; `elektrail_aircraft::TURBULENCE_GRID_S`), the air velocity
/// at the aircraft's position at `t` with the turbulence's mean over the step
/// and the external force `f_ext` (the tether) are held over the step.
/// Returns the air velocity held over the step [m/s] (frame A); the caller
/// pushes the new true state to the navigation sensor when the aircraft is
/// the one measured. An
/// aircraft state the model refuses (non-finite, outside its envelope) is
/// [`OffshoreError::Refused`], as in the take-off's climb-out.
pub fn advance_aircraft(
    a: &mut Aircraft,
    wind: &mut Wind,
    t: f64,
    h: f64,
    f_ext: &Vector3<f64>,
) -> Result<Vector3<f64>, OffshoreError> {
    let s = a.state();
    let pos = s.pos;
    let t1 = t + h;
    // the inputs were validated and h is the landing's own step: what the
    // aircraft model refuses here is the state this sample flew into
    wind.advance_to(t1.max(wind.time()), s.airspeed, s.pos.z)
        .map_err(OffshoreError::Refused)?;
    let w = wind.velocity_over(t, t1, &pos);
    a.step(h, &w, f_ext).map_err(OffshoreError::Refused)?;
    Ok(w)
}
