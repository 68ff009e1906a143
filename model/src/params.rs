//! Every parameter of the model in one serde struct; defaults are the paper's
//! Tables 4–7 plus the assumptions of §2.2. Loadable from TOML (any subset of
//! fields; the rest keep their defaults) and validated with errors that name the
//! field and the allowed range.

use serde::{Deserialize, Serialize};

use crate::cord::CordCoefficients;

/// Which form of the equations of motion to integrate.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum EomForm {
    /// Force balance assembled from eqs. 3–12 and 13/14, friction always opposing
    /// motion with the normal force of eq. 8 (the default).
    #[default]
    Consistent,
    /// Eqs. 15–19 exactly as printed: the μ·d cord-friction term aids the motion
    /// in the acceleration phases and the lift relief of friction has the wrong
    /// sign in eq. 18. Kept to quantify the effect (docs/paper-reproduction.md).
    AsPrinted,
}

/// Motor force law in the BLLS phases (acceleration and deceleration).
/// TOML: `motor_law = "constant"`, or
/// `[motor_law.accel_limit]` with `fraction = 0.99`. (Externally tagged:
/// the FMU's bincode state serialisation cannot read internally tagged enums.)
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum MotorLaw {
    /// The paper's drive (§2.2, Table 4): constant F_m forwards while
    /// accelerating, constant −F_br while decelerating (the default).
    #[default]
    Constant,
    /// Acceleration-limiting feedback (§3.2's proposal: reduce or reverse the
    /// motor force at the cord peak):
    /// F_motor = clamp(m·a_lim − F_rest, −F_br, F_m) with a_lim = ±`fraction`
    /// × the group's limit (5 g with the UAV, 10 g without), + accelerating,
    /// − decelerating, and F_rest the sum of every other force term of eqs.
    /// 13/14. An ideal, lag-free force controller: assumed.
    AccelLimit {
        /// Target |ẍ| as a fraction of the applicable limit [-], in (0, 1].
        fraction: f64,
    },
}

/// One bungee launch-and-landing system (BLLS) end: Tables 6 and 7.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Blls {
    /// `b0` [m]: length of one relaxed elastic cord (Tables 6/7).
    pub b0: f64,
    /// `n_bl` [-]: number of BLLSs in parallel (Tables 6/7).
    pub n_bl: u32,
    /// `n_e` [-]: number of elastic cords in parallel per BLLS (Tables 6/7).
    pub n_e: u32,
    /// Coefficients of eq. 2 [N/m^i]. `None`: Tables 2/3 for b0 = 5 m or 5.5 m,
    /// otherwise the 5 m table rescaled to equal strain (Tables 2/3 show exactly
    /// this relation between their 5 m and 5.5 m rows).
    #[serde(default)]
    pub coefficients: Option<CordCoefficients>,
}

impl Blls {
    /// Eq. 2 coefficients in use for this BLLS.
    pub fn cord(&self) -> CordCoefficients {
        self.coefficients
            .clone()
            .unwrap_or_else(|| CordCoefficients::for_length(self.b0))
    }
    /// Force of one cord F_e,1 [N] at elongation `x_e` [m] on `branch`
    /// (eq. 2) with the coefficients of [`Blls::cord`], read in place (no
    /// copy of the tables per evaluation).
    pub fn f_e1(&self, x_e: f64, branch: crate::cord::Branch) -> f64 {
        match (&self.coefficients, CordCoefficients::paper_table(self.b0)) {
            (Some(c), _) => c.f_e1(x_e, branch),
            (None, Some(t)) => t.f_e1(x_e, branch),
            (None, None) => CordCoefficients::for_length(self.b0).f_e1(x_e, branch),
        }
    }

    /// `n_bl · n_e` [-]: cords acting in parallel (eq. 3).
    pub fn n_cords(&self) -> f64 {
        f64::from(self.n_bl) * f64::from(self.n_e)
    }
}

/// All model parameters, SI units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Parameters {
    /// `m_uav` [kg]: UAV mass (Table 5).
    pub m_uav: f64,
    /// `m_c` [kg]: carriage mass (Table 5).
    pub m_c: f64,
    /// `m_bt` [kg]: bungee trolley mass (Table 5).
    pub m_bt: f64,
    /// `A_c` [m²]: cross-sectional area of the carriage (Table 5).
    pub a_c: f64,
    /// `A_uav` [m²]: aerodynamic surface of the wing (Table 5).
    pub a_uav: f64,
    /// `C_d,c` [-]: drag coefficient of the carriage (Table 5).
    pub c_d_c: f64,
    /// `C_d,uav` [-]: drag coefficient of the UAV with high-lift system (Table 5).
    pub c_d_uav: f64,
    /// `C_l,uav` [-]: lift coefficient of the UAV with high-lift system (Table 5).
    pub c_l_uav: f64,
    /// `d` [m]: vertical offset between bungee trolley and pulleys (Table 5, eqs. 11–12).
    pub d: f64,
    /// `μ` [-]: rolling friction coefficient (Table 5, eq. 10).
    pub mu: f64,
    /// `ρ_air` [kg/m³]: air density (Table 5).
    pub rho_air: f64,
    /// `F_m` [N]: electric motor forwards force, constant (Table 4).
    pub f_m: f64,
    /// `T` [N]: UAV thrust force, constant during take-off (Table 4).
    pub thrust: f64,
    /// `F_br` [N]: motor backwards (braking) force, constant (Table 4).
    pub f_br: f64,
    /// `g` [m/s²]: gravitational acceleration. Not in the paper's tables;
    /// 9.81 is the value behind its "5 g = 49.05 m/s²" (Table 10).
    pub g: f64,
    /// Acceleration BLLS (Table 6).
    pub bls_acc: Blls,
    /// Deceleration BLLS (Table 7).
    pub bls_dec: Blls,
    /// `e_i` [-]: initial elongation of the acceleration cords, fraction of b0
    /// (Tables 8 and 10: 80 %).
    pub e_i: f64,
    /// `v_sync` [m/s]: take-off and landing speed of the UAV, the carriage's
    /// target speed (§2.2 assumptions: 25 m/s).
    pub v_sync: f64,
    /// `t_sync` [s]: landing synchronisation window (§2.2 assumptions: 0.2 s).
    pub t_sync: f64,
    /// UAV acceleration limit [m/s²] (§2.2: 5 g).
    pub a_max_uav: f64,
    /// Carriage acceleration limit without the UAV [m/s²] (§2.2: 10 g).
    pub a_max_carriage: f64,
    /// Largest cord elongation e = x_e/b0 [-] where the eq. 2 polynomials are
    /// trusted; at most 1.0 with the built-in tables (larger only when both
    /// BLLSs carry user coefficients). Assumed 1.0: beyond 100 % the rebound polynomial of Table 2
    /// grows fourfold within another 20 % and the stretch polynomial of Table 3
    /// stops increasing at 114–118 %, both signs of extrapolation.
    pub e_max: f64,
    /// Form of the equations of motion.
    pub eom_form: EomForm,
    /// Motor force law in the BLLS phases (default: the paper's constant forces).
    pub motor_law: MotorLaw,
}

impl Default for Parameters {
    fn default() -> Self {
        Self {
            m_uav: 317.0,
            m_c: 550.0,
            m_bt: 40.0,
            a_c: 1.53,
            a_uav: 14.4,
            c_d_c: 0.82,
            c_d_uav: 0.15,
            c_l_uav: 1.5,
            d: 0.25,
            mu: 0.1,
            rho_air: 1.225,
            f_m: 4000.0,
            thrust: 750.0,
            f_br: 4000.0,
            g: 9.81,
            bls_acc: Blls {
                b0: 5.0,
                n_bl: 2,
                n_e: 23,
                coefficients: None,
            },
            bls_dec: Blls {
                b0: 5.5,
                n_bl: 2,
                n_e: 15,
                coefficients: None,
            },
            e_i: 0.8,
            v_sync: 25.0,
            t_sync: 0.2,
            a_max_uav: 49.05,
            a_max_carriage: 98.1,
            e_max: 1.0,
            eom_form: EomForm::Consistent,
            motor_law: MotorLaw::Constant,
        }
    }
}

/// Shortest relaxed cord length b0 accepted [m] (assumed; see `validate`).
pub const B0_MIN: f64 = 0.1;

/// Smallest mass accepted for m_uav, m_c and m_bt [kg]. Assumed: a tenth of
/// a hobby UAV's, 1/40 of the paper's lightest body (the 40 kg trolley,
/// Table 5); every phase of the paper's system still runs with any one mass
/// at this bound (tests/invariants.rs). m_c = 1e-300 kg ended in "step size
/// underflow" of the integrator instead of a named error.
pub const MASS_MIN_KG: f64 = 1.0;
/// Largest mass accepted for m_uav, m_c and m_bt [kg]. Assumed: ten tonnes,
/// about 30× the AP3's 317 kg and 18× the 550 kg carriage (Table 5), above
/// the largest airborne-wind-energy aircraft built (Makani M600, ≈ 1 t).
pub const MASS_MAX_KG: f64 = 1e4;
/// Largest force accepted for F_m, T and F_br [N]. Assumed: 25× the paper's
/// 4 kN motor (Table 4); at [`MASS_MIN_KG`] it is 10⁴ g, where the run still
/// ends by its events (tests/invariants.rs).
pub const FORCE_MAX_N: f64 = 1e5;
/// Largest area accepted for A_c and A_uav [m²]. Assumed: the aircraft
/// model's bound on its reference area (`aircraft.s_ref` ≤ 1e3 m²), 70× the
/// AP3-like wing's 14.4 m² and 650× the carriage's 1.53 m² (Table 5), above
/// an Airbus A380's wing (845 m²); every phase of the paper's system still
/// runs at it, also on the lightest masses (tests/invariants.rs).
pub const AREA_MAX_M2: f64 = 1e3;
/// Largest acceleration limit accepted for a_max_uav and a_max_carriage
/// [m/s²]. Assumed: ≈ 100 g, 20× the UAV's 5 g and 10× the carriage's 10 g
/// (§2.2) and 10× the aircraft model's largest load factor
/// (`aircraft.n_z_max` ≤ 10): a limit above it is no structural limit of a
/// UAV or a carriage, only a switched-off criterion.
pub const ACCEL_LIMIT_MAX_M_S2: f64 = 1e3;

/// A parameter outside its allowed range.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("parameter `{field}` = {value} is invalid: allowed {allowed}")]
pub struct ParamError {
    /// Dotted field name as in the TOML file.
    pub field: String,
    /// The rejected value, formatted.
    pub value: String,
    /// The allowed range, in words.
    pub allowed: String,
}

/// Error loading a parameter file.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    #[error("cannot parse parameter file: {0}")]
    Parse(String),
    #[error(transparent)]
    Invalid(#[from] ParamError),
}

fn check(
    field: &str,
    v: f64,
    lo: f64,
    hi: f64,
    lo_open: bool,
    words: &str,
) -> Result<(), ParamError> {
    let ok = v.is_finite() && (if lo_open { v > lo } else { v >= lo }) && v <= hi;
    if ok {
        Ok(())
    } else {
        Err(ParamError {
            field: field.to_string(),
            value: crate::number::shown(v),
            allowed: words.to_string(),
        })
    }
}

impl Parameters {
    /// Parse TOML (fields absent keep the paper's defaults) and validate.
    pub fn from_toml_str(s: &str) -> Result<Self, LoadError> {
        let p: Parameters = toml_de(s)?;
        p.validate()?;
        Ok(p)
    }

    /// Reject any value outside its physical or model-validity range.
    pub fn validate(&self) -> Result<(), ParamError> {
        // masses and forces: ranges assumed ([`MASS_MIN_KG`] etc.)
        let masses = "in [1, 1e4] kg (assumed)";
        check("m_uav", self.m_uav, MASS_MIN_KG, MASS_MAX_KG, false, masses)?;
        check("m_c", self.m_c, MASS_MIN_KG, MASS_MAX_KG, false, masses)?;
        check("m_bt", self.m_bt, MASS_MIN_KG, MASS_MAX_KG, false, masses)?;
        let areas = "in [0, 1e3] m² (upper bound assumed)";
        check("a_c", self.a_c, 0.0, AREA_MAX_M2, false, areas)?;
        check("a_uav", self.a_uav, 0.0, AREA_MAX_M2, false, areas)?;
        check("c_d_c", self.c_d_c, 0.0, 10.0, false, "in [0, 10]")?;
        check("c_d_uav", self.c_d_uav, 0.0, 10.0, false, "in [0, 10]")?;
        check("c_l_uav", self.c_l_uav, 0.0, 10.0, false, "in [0, 10]")?;
        check("d", self.d, 0.0, 10.0, true, "in (0, 10] m")?;
        check("mu", self.mu, 0.0, 1.0, false, "in [0, 1]")?;
        check("rho_air", self.rho_air, 0.0, 2.0, true, "in (0, 2] kg/m³")?;
        let forces = "in [0, 1e5] N (assumed)";
        check("f_m", self.f_m, 0.0, FORCE_MAX_N, false, forces)?;
        check("thrust", self.thrust, 0.0, FORCE_MAX_N, false, forces)?;
        check("f_br", self.f_br, 0.0, FORCE_MAX_N, false, forces)?;
        check("g", self.g, 0.0, 30.0, true, "in (0, 30] m/s²")?;
        // The built-in polynomials (Tables 2-3) are trusted up to e = 1; a
        // larger bound needs user coefficients on both BLLSs.
        let own = self.bls_acc.coefficients.is_some() && self.bls_dec.coefficients.is_some();
        if own {
            check(
                "e_max",
                self.e_max,
                0.0,
                3.0,
                true,
                "in (0, 3] with user cord coefficients",
            )?;
        } else {
            check(
                "e_max",
                self.e_max,
                0.0,
                1.0,
                true,
                "in (0, 1] with the paper's cord polynomials (Tables 2-3)",
            )?;
        }
        check(
            "e_i",
            self.e_i,
            0.0,
            self.e_max,
            true,
            &format!("in (0, e_max = {}]", self.e_max),
        )?;
        check("v_sync", self.v_sync, 0.0, 200.0, true, "in (0, 200] m/s")?;
        check("t_sync", self.t_sync, 0.0, 60.0, false, "in [0, 60] s")?;
        let limits = "in (0, 1e3] m/s² (upper bound assumed)";
        let a_max = ACCEL_LIMIT_MAX_M_S2;
        check("a_max_uav", self.a_max_uav, 0.0, a_max, true, limits)?;
        check(
            "a_max_carriage",
            self.a_max_carriage,
            0.0,
            a_max,
            true,
            limits,
        )?;
        if let MotorLaw::AccelLimit { fraction } = self.motor_law {
            check(
                "motor_law.accel_limit.fraction",
                fraction,
                0.0,
                1.0,
                true,
                "in (0, 1] (fraction of the 5 g / 10 g limit)",
            )?;
        }
        for (name, b) in [("bls_acc", &self.bls_acc), ("bls_dec", &self.bls_dec)] {
            // Lower bound assumed: the eq. 2 tables rescaled to equal strain
            // scale coefficient i by (5 m / b0)^i; below 0.1 m that leaves the
            // range where the strain x_e/b0 and the forces stay finite (issue 7).
            check(
                &format!("{name}.b0"),
                b.b0,
                B0_MIN,
                100.0,
                false,
                "in [0.1, 100] m",
            )?;
            for (f, n) in [("n_bl", b.n_bl), ("n_e", b.n_e)] {
                if n == 0 || n > 1000 {
                    return Err(ParamError {
                        field: format!("{name}.{f}"),
                        value: n.to_string(),
                        allowed: "an integer in [1, 1000]".into(),
                    });
                }
            }
            if let Some(c) = &b.coefficients {
                for (k, v) in c.rebound.iter().chain(c.stretch.iter()).enumerate() {
                    if !v.is_finite() {
                        return Err(ParamError {
                            field: format!(
                                "{name}.coefficients.{}[{}]",
                                if k < 9 { "rebound" } else { "stretch" },
                                k % 9
                            ),
                            value: crate::number::shown(*v),
                            allowed: "a finite number".into(),
                        });
                    }
                }
            }
        }
        Ok(())
    }

    /// Total mass of a group of coupled bodies [kg].
    pub fn mass(&self, trolley: bool, carriage: bool, uav: bool) -> f64 {
        let mut m = 0.0;
        if trolley {
            m += self.m_bt;
        }
        if carriage {
            m += self.m_c;
        }
        if uav {
            m += self.m_uav;
        }
        m
    }
}

/// Parse `s` as an overlay on the defaults: any subset of fields, at any
/// depth (`[bls_dec]` with only `n_e = 16` keeps b0 = 5.5 m and n_bl = 2).
/// Unknown keys are still rejected.
fn toml_de(s: &str) -> Result<Parameters, LoadError> {
    let parse = |e: &dyn std::fmt::Display| LoadError::Parse(e.to_string());
    let overlay: toml::Table = toml::from_str(s).map_err(|e| parse(&e))?;
    let mut base = toml::Table::try_from(Parameters::default()).map_err(|e| parse(&e))?;
    merge(&mut base, overlay);
    toml::Value::Table(base).try_into().map_err(|e| parse(&e))
}

fn merge(base: &mut toml::Table, overlay: toml::Table) {
    for (k, v) in overlay {
        match (base.get_mut(&k), v) {
            (Some(toml::Value::Table(b)), toml::Value::Table(o)) => merge(b, o),
            (_, v) => {
                base.insert(k, v);
            }
        }
    }
}
