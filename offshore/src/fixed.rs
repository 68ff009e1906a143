//! Fixed-ground quantities of a parameter set, computed once and cached per
//! thread (they cost ~ms at the model's reference tolerance; a campaign calls
//! [`crate::land`] thousands of times with the same parameters). Pure: the
//! cache never changes a result.

use std::cell::RefCell;

use elektrail_model::run::{default_x_br_i, x_start};
use elektrail_model::{reproduce, Parameters, Tolerances};

use crate::error::OffshoreError;
use crate::sync::{plan_stroke, run_config};

/// What the fixed-ground system gives for one parameter set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FixedGround {
    /// Default x_br,i [m] (both operations fit on fixed ground).
    pub x_br_i: f64,
    /// Carriage start x₀ [m].
    pub x_start: f64,
    /// Rail coordinate of the capture zone [m]: the carriage's position at
    /// v_sync on fixed ground in calm air (the origin of frame A).
    pub x_capture: f64,
    /// This model's fixed-ground system length L (eq. 30) [m].
    pub system_length_m: f64,
}

thread_local! {
    static CACHE: RefCell<Vec<(Parameters, FixedGround)>> = const { RefCell::new(Vec::new()) };
}

fn compute(p: &Parameters) -> Result<FixedGround, OffshoreError> {
    // a parameter set inside every field's range can still be a design whose
    // fixed-ground phases fail (e.g. m_c = 1e4 kg: v_sync is not reached):
    // say that it is the parameter set, and what needs it
    let m = |e: elektrail_model::ModelError| {
        OffshoreError::Model(format!(
            "params: the fixed-ground system of these parameters does not work ({e}); \
             the offshore landing and take-off size x_br_i, the capture zone and the rail \
             length from it: check the design with `elektrail run` / `elektrail paper` first"
        ))
    };
    let x_br_i = default_x_br_i(p).map_err(m)?;
    let cfg = run_config(p, x_br_i, p.v_sync, Tolerances::default());
    let plan = plan_stroke(&cfg, 0.0).map_err(m)?;
    let rep = reproduce(p, Tolerances::default()).map_err(m)?;
    Ok(FixedGround {
        x_br_i,
        x_start: x_start(p),
        x_capture: plan.x_sync_m,
        system_length_m: rep.lengths.system_m,
    })
}

/// The fixed-ground quantities of `p` (cached, last 8 parameter sets per thread).
pub fn fixed_ground(p: &Parameters) -> Result<FixedGround, OffshoreError> {
    if let Some(f) = CACHE.with(|c| c.borrow().iter().find(|(q, _)| q == p).map(|e| e.1)) {
        return Ok(f);
    }
    let f = compute(p)?;
    CACHE.with(|c| {
        let mut c = c.borrow_mut();
        if c.len() >= 8 {
            c.remove(0);
        }
        c.push((p.clone(), f));
    });
    Ok(f)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Review 7 F7: a design inside every field's range whose fixed-ground
    /// phases fail is an error that names the parameter set, not only the
    /// model's phase.
    #[test]
    fn an_infeasible_design_is_named_as_the_parameter_set() {
        let p = Parameters {
            m_c: 1e4,
            ..Parameters::default()
        };
        p.validate().expect("m_c = 1e4 kg is inside its range");
        let e = fixed_ground(&p).unwrap_err().to_string();
        assert!(
            e.contains("params: the fixed-ground system of these parameters does not work"),
            "{e}"
        );
        assert!(fixed_ground(&Parameters::default()).is_ok());
    }
}
