//! Linear response amplitude operators (RAOs): complex transfer functions
//! H_j(ω, β) from the wave elevation at the platform's motion reference
//! point to rigid-body motion j.
//!
//! Convention (e^{+iωt}, as WAMIT): a regular wave of amplitude a gives the
//! elevation `η(t) = Re(a e^{iωt})` at the reference point and the response
//! `x_j(t) = Re(H_j a e^{iωt}) = a |H_j| cos(ωt + arg H_j)`; the phase is the
//! lead of the response over the wave crest at the reference point.
//! Units of |H|: m/m for surge, sway, heave; rad/m for roll, pitch, yaw.
//! β [rad] is the wave propagation direction relative to the platform x axis
//! (β = 0: waves travel towards +x), body axes x forward, y port, z up;
//! roll, pitch, yaw are right-handed rotations about x, y, z.

use std::path::Path;

use crate::complex::Complex;
use crate::error::{check, positive, Result, WaveError};
use crate::fmath;

/// Standard gravity g [m/s²].
pub const G: f64 = 9.806_65;

/// Rigid-body degree of freedom.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize, serde::Deserialize,
)]
pub enum Dof {
    /// Translation along x [m].
    Surge = 0,
    /// Translation along y [m].
    Sway = 1,
    /// Translation along z [m].
    Heave = 2,
    /// Rotation about x [rad].
    Roll = 3,
    /// Rotation about y [rad].
    Pitch = 4,
    /// Rotation about z [rad].
    Yaw = 5,
}

impl Dof {
    /// All six, in index order.
    pub const ALL: [Dof; 6] = [
        Dof::Surge,
        Dof::Sway,
        Dof::Heave,
        Dof::Roll,
        Dof::Pitch,
        Dof::Yaw,
    ];

    /// Index 0…5.
    pub fn index(self) -> usize {
        self as usize
    }

    /// Lower-case name as used in CSV files.
    pub fn name(self) -> &'static str {
        ["surge", "sway", "heave", "roll", "pitch", "yaw"][self.index()]
    }

    /// Parse a lower-case or capitalised name (`heave`, `Heave`, …) or index 1…6 (WAMIT mode numbers).
    pub fn parse(s: &str) -> Option<Dof> {
        let t = s.trim().to_ascii_lowercase();
        Dof::ALL
            .iter()
            .copied()
            .find(|d| d.name() == t || (d.index() + 1).to_string() == t)
    }
}

/// RAO of one DOF tabulated on a (heading × ω) grid, bilinearly interpolated
/// on real and imaginary parts. Below the lowest ω the value at the lowest ω is
/// held (long-wave limit); **above the highest ω the RAO is zero** (no response
/// to waves shorter than the table resolves — give the table up to where |H|
/// has decayed). Heading periodic (2π) when several headings are given,
/// ignored when there is one. The headings must cover the circle: the wrap gap
/// from the last heading to the first + 2π may not exceed 1.5 × the largest
/// interior heading spacing (a table over 0…π of a port–starboard symmetric
/// body needs [`RaoSet::mirrored`]); a full circle listing both h and h + 2π
/// is accepted when the two rows agree (the duplicate is dropped).
///
/// Deserialised through [`RaoTable::new`] (the same grid checks as a CSV).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(try_from = "RaoTableFields")]
pub struct RaoTable {
    omega: Vec<f64>,
    heading: Vec<f64>,
    /// values[h * omega.len() + w]
    values: Vec<Complex>,
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct RaoTableFields {
    omega: Vec<f64>,
    heading: Vec<f64>,
    values: Vec<Complex>,
}

impl TryFrom<RaoTableFields> for RaoTable {
    type Error = WaveError;
    fn try_from(f: RaoTableFields) -> Result<Self> {
        Self::new(f.omega, f.heading, f.values)
    }
}

impl RaoTable {
    /// Build from sorted grids; `values[h][w]` = H at heading h, frequency w.
    pub fn new(omega: Vec<f64>, heading: Vec<f64>, values: Vec<Complex>) -> Result<Self> {
        let err = |m: String| WaveError::Table {
            source_name: "RAO table".into(),
            message: m,
        };
        if omega.is_empty() || heading.is_empty() || values.len() != omega.len() * heading.len() {
            return Err(err(
                "grid incomplete: need one value per (heading, omega)".into()
            ));
        }
        for w in omega.windows(2) {
            if w[1] <= w[0] {
                return Err(err("omega_rad_s values must be strictly increasing".into()));
            }
        }
        for w in heading.windows(2) {
            if w[1] <= w[0] {
                return Err(err("heading_rad values must be strictly increasing".into()));
            }
        }
        for &w in &omega {
            positive("omega_rad_s", w, "omega_rad_s > 0")?;
        }
        if let Some(v) = values
            .iter()
            .find(|v| !(v.re.is_finite() && v.im.is_finite()))
        {
            return Err(err(format!(
                "values must be finite (found {} + {} i)",
                v.re, v.im
            )));
        }
        let two_pi = 2.0 * std::f64::consts::PI;
        let (mut heading, mut values) = (heading, values);
        let nw = omega.len();
        if heading.len() > 1 {
            let span = heading[heading.len() - 1] - heading[0];
            if (span - two_pi).abs() <= 1e-9 * two_pi {
                // full circle listing both ends: the last row must repeat the first
                let last = heading.len() - 1;
                let scale = values.iter().map(|v| v.abs()).fold(0.0, f64::max);
                for w in 0..nw {
                    let (a, b) = (values[w], values[last * nw + w]);
                    if (a - b).abs() > 1e-6 * scale + 1e-300 {
                        return Err(err(format!(
                            "heading_rad {} and {} are the same heading (2π apart) but differ at omega_rad_s {}: {:?} vs {:?}",
                            heading[0], heading[last], omega[w], a, b
                        )));
                    }
                }
                heading.pop();
                values.truncate(last * nw);
            } else if span >= two_pi {
                return Err(err(
                    "heading_rad values must span less than 2π (or exactly 2π with equal end rows)"
                        .into(),
                ));
            }
        }
        if heading.len() > 1 {
            let interior = heading.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
            let (first, last) = (heading[0], heading[heading.len() - 1]);
            let gap = first + two_pi - last;
            if gap > 1.5 * interior * (1.0 + 1e-9) {
                return Err(err(format!(
                    "headings cover only {first} … {last} rad: the gap from {last} round to {} rad ({gap:.4} rad) exceeds 1.5 × the largest interior spacing ({interior:.4} rad), so headings in it would be interpolated across the uncovered part of the circle; give the missing headings or, for a port–starboard symmetric body, mirror the table (RaoSet::from_csv_path_mirrored, CLI --rao-mirror)",
                    first + two_pi
                )));
            }
        }
        Ok(Self {
            omega,
            heading,
            values,
        })
    }

    /// Largest tabulated frequency [rad/s]; the RAO is zero above it.
    pub fn omega_max(&self) -> f64 {
        self.omega[self.omega.len() - 1]
    }

    /// Frequencies [rad/s].
    pub fn omegas(&self) -> &[f64] {
        &self.omega
    }
    /// Headings [rad].
    pub fn headings(&self) -> &[f64] {
        &self.heading
    }
    /// Value at grid node (heading index, ω index).
    pub fn node(&self, h: usize, w: usize) -> Complex {
        self.values[h * self.omega.len() + w]
    }

    /// Where `omega` falls on the frequency grid (see [`RaoTable::eval`]).
    fn omega_at(&self, omega: f64) -> OmegaAt {
        let n = self.omega.len();
        if omega <= self.omega[0] {
            return OmegaAt::Node(0);
        }
        if n == 1 {
            return if omega > self.omega[0] {
                OmegaAt::Zero
            } else {
                OmegaAt::Node(0) // NaN
            };
        }
        if omega > self.omega[n - 1] {
            return OmegaAt::Zero;
        }
        if omega == self.omega[n - 1] {
            return OmegaAt::Node(n - 1);
        }
        let j = self.omega.partition_point(|&w| w <= omega).clamp(1, n - 1);
        let f = (omega - self.omega[j - 1]) / (self.omega[j] - self.omega[j - 1]);
        OmegaAt::Lerp(j, f)
    }

    /// [`RaoTable::omega_at`] starting the search at cell `hint` (the
    /// previous point's, for points in ascending ω; updated): the same cell
    /// and weight, since on a strictly increasing grid exactly one cell j has
    /// ω_{j−1} ≤ ω < ω_j.
    fn omega_at_hinted(&self, omega: f64, hint: &mut usize) -> OmegaAt {
        let w = &self.omega;
        let n = w.len();
        if n < 2 || !(omega > w[0] && omega < w[n - 1]) {
            return self.omega_at(omega); // ends, outside, a single node, NaN
        }
        let mut j = (*hint).clamp(1, n - 1);
        let mut steps = 0;
        while w[j] <= omega && j < n - 1 && steps < 4 {
            j += 1;
            steps += 1;
        }
        if !(w[j - 1] <= omega && omega < w[j]) {
            j = w.partition_point(|&x| x <= omega).clamp(1, n - 1);
        }
        *hint = j;
        OmegaAt::Lerp(j, (omega - w[j - 1]) / (w[j] - w[j - 1]))
    }

    fn interp_omega(&self, h: usize, at: OmegaAt) -> Complex {
        match at {
            OmegaAt::Node(w) => self.node(h, w),
            OmegaAt::Zero => Complex::ZERO,
            OmegaAt::Lerp(j, f) => {
                let (a, b) = (self.node(h, j - 1), self.node(h, j));
                a + (b - a).scale(f)
            }
        }
    }

    /// Where (ω, β) falls on the table's grids: the bracketing headings (or
    /// the single one) and frequencies with their interpolation weights.
    fn bracket(&self, omega: f64, beta: f64) -> Bracket {
        let omega = self.omega_at(omega);
        Bracket {
            omega,
            heading: self.heading_at(beta),
        }
    }

    /// [`RaoTable::bracket`] with the frequency search from `hint.cell` and
    /// the heading part reused when β is the previous point's (bit for bit the
    /// same bracket).
    fn bracket_hinted(&self, omega: f64, beta: f64, hint: &mut Hint) -> Bracket {
        let omega = self.omega_at_hinted(omega, &mut hint.cell);
        let heading = match hint.heading {
            Some((b, h)) if b == beta.to_bits() => h,
            _ => {
                let h = self.heading_at(beta);
                hint.heading = Some((beta.to_bits(), h));
                h
            }
        };
        Bracket { omega, heading }
    }

    /// The heading part of [`RaoTable::bracket`].
    fn heading_at(&self, beta: f64) -> HeadingBracket {
        let nh = self.heading.len();
        if nh == 1 {
            return None;
        }
        let two_pi = 2.0 * std::f64::consts::PI;
        let h0 = self.heading[0];
        // wrap β into [h0, h0 + 2π)
        let b = h0 + (beta - h0).rem_euclid(two_pi);
        let j = self.heading.partition_point(|&h| h <= b);
        let (i0, i1, x0, x1) = if j == 0 || j >= nh {
            // between last heading and first + 2π
            (nh - 1, 0, self.heading[nh - 1], h0 + two_pi)
        } else {
            (j - 1, j, self.heading[j - 1], self.heading[j])
        };
        Some((i0, i1, (b - x0) / (x1 - x0)))
    }

    /// The interpolated value at a [`RaoTable::bracket`] of this table's
    /// grids (or of a table with the same grids).
    fn eval_at(&self, br: &Bracket) -> Complex {
        match br.heading {
            None => self.interp_omega(0, br.omega),
            Some((i0, i1, f)) => {
                let a = self.interp_omega(i0, br.omega);
                // on heading i0 (weight 0, e.g. head seas): a + (c − a)·0 is
                // a bit for bit (finite values) unless a part of a is −0
                let neg_zero = |x: f64| x == 0.0 && x.is_sign_negative();
                if f == 0.0 && !neg_zero(a.re) && !neg_zero(a.im) {
                    return a;
                }
                let c = self.interp_omega(i1, br.omega);
                a + (c - a).scale(f)
            }
        }
    }

    /// H(ω, β), ω [rad/s], β [rad]: linear in ω (zero above the grid, the
    /// first node's value at and below its first frequency), then linear in
    /// β between the bracketing headings (periodic).
    pub fn eval(&self, omega: f64, beta: f64) -> Complex {
        self.eval_at(&self.bracket(omega, beta))
    }

    /// Same frequency and heading grids as `other`.
    fn same_grids(&self, other: &RaoTable) -> bool {
        self.omega == other.omega && self.heading == other.heading
    }
}

/// Position of ω on a frequency grid.
#[derive(Debug, Clone, Copy)]
enum OmegaAt {
    /// At (or below the first) node.
    Node(usize),
    /// Above the grid (or beyond a single node): zero response.
    Zero,
    /// Between nodes j − 1 and j, weight f of node j.
    Lerp(usize, f64),
}

/// The heading part of a [`Bracket`]: (heading i0, heading i1, weight of
/// i1), `None` for a single heading.
type HeadingBracket = Option<(usize, usize, f64)>;

/// Where the previous point fell ([`RaoTable::bracket_hinted`]): its
/// frequency cell and (β bits, heading bracket).
#[derive(Debug, Clone, Copy, Default)]
struct Hint {
    cell: usize,
    heading: Option<(u64, HeadingBracket)>,
}

/// Position of (ω, β) on a table's grids.
#[derive(Debug, Clone, Copy)]
struct Bracket {
    omega: OmegaAt,
    /// (heading i0, heading i1, weight of i1); `None` for a single heading.
    heading: Option<(usize, usize, f64)>,
}

/// RAO tables for any subset of the six DOFs (absent DOF: zero response).
/// The tables are shared (`Arc`): cloning a set — every landing of a campaign
/// clones its sea configuration — copies six pointers, not the tables.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RaoSet {
    tables: [Option<std::sync::Arc<RaoTable>>; 6],
}

impl serde::Serialize for RaoSet {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let tables: Vec<Option<&RaoTable>> = self.tables.iter().map(|t| t.as_deref()).collect();
        let mut st = s.serialize_struct("RaoSet", 1)?;
        st.serialize_field("tables", &tables)?;
        st.end()
    }
}

/// `{"tables": [six entries, surge … yaw, each a table or null]}`, each
/// table through [`RaoTable::new`].
impl<'de> serde::Deserialize<'de> for RaoSet {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        #[derive(serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        struct Fields {
            tables: [Option<RaoTable>; 6],
        }
        let f = Fields::deserialize(d)?;
        let mut set = RaoSet::new();
        for (dof, t) in Dof::ALL.into_iter().zip(f.tables) {
            if let Some(t) = t {
                set.insert(dof, t);
            }
        }
        Ok(set)
    }
}

impl RaoSet {
    /// Empty set.
    pub fn new() -> Self {
        Self::default()
    }

    /// Set the table of one DOF.
    pub fn insert(&mut self, dof: Dof, table: RaoTable) {
        self.tables[dof.index()] = Some(std::sync::Arc::new(table));
    }

    /// Table of one DOF, if given.
    pub fn get(&self, dof: Dof) -> Option<&RaoTable> {
        self.tables[dof.index()].as_deref()
    }

    /// H_dof(ω, β); zero if the DOF has no table.
    pub fn eval(&self, dof: Dof, omega: f64, beta: f64) -> Complex {
        self.get(dof).map_or(Complex::ZERO, |t| t.eval(omega, beta))
    }

    /// H_dof(ω_k, β_k) of every DOF at every point `(ω_k, β_k)`, indexed by
    /// [`Dof::index`] (zeros for a DOF without a table): the values of
    /// [`RaoSet::eval`] bit for bit, with the grid search done once per
    /// point for all tables that share their grids (a BEM database's six),
    /// starting from the previous point's cell (a synthesis's components come
    /// in ascending ω), and the heading bracket reused while β repeats (a
    /// long-crested sea).
    pub fn eval_points(&self, points: &[(f64, f64)]) -> [Vec<Complex>; 6] {
        // for each table, the first table with the same grids
        let mut lead = [usize::MAX; 6];
        for i in 0..6 {
            if let Some(t) = self.tables[i].as_deref() {
                lead[i] = (0..i)
                    .find(|&k| {
                        lead[k] == k && self.tables[k].as_deref().is_some_and(|o| o.same_grids(t))
                    })
                    .unwrap_or(i);
            }
        }
        let mut out: [Vec<Complex>; 6] = Default::default();
        for v in out.iter_mut() {
            v.reserve_exact(points.len());
        }
        let mut br: [Option<Bracket>; 6] = [None; 6];
        let mut hint = [Hint::default(); 6];
        for &(omega, beta) in points {
            for i in 0..6 {
                let value = match self.tables[i].as_deref() {
                    Some(t) => {
                        let b = if lead[i] == i {
                            let b = t.bracket_hinted(omega, beta, &mut hint[i]);
                            br[i] = Some(b);
                            b
                        } else {
                            br[lead[i]].expect("lead table bracketed first")
                        };
                        t.eval_at(&b)
                    }
                    None => Complex::ZERO,
                };
                out[i].push(value);
            }
        }
        out
    }

    /// Largest tabulated frequency over all DOFs [rad/s] (None if empty); the
    /// RAOs are zero above their table's ω_max.
    pub fn omega_max(&self) -> Option<f64> {
        self.tables
            .iter()
            .flatten()
            .map(|t| t.omega_max())
            .reduce(f64::max)
    }

    /// Read an RAO CSV file; see [`RaoSet::from_csv_str`] for the format.
    pub fn from_csv_path(path: &Path) -> Result<Self> {
        Self::from_csv_path_opt(path, false)
    }

    /// Read an RAO CSV file of a **port–starboard symmetric** body and complete
    /// it by mirroring (see [`RaoSet::from_csv_str_mirrored`]).
    pub fn from_csv_path_mirrored(path: &Path) -> Result<Self> {
        Self::from_csv_path_opt(path, true)
    }

    /// [`from_csv_path`](Self::from_csv_path) or, with `mirror`,
    /// [`from_csv_path_mirrored`](Self::from_csv_path_mirrored).
    pub fn from_csv_path_opt(path: &Path, mirror: bool) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| WaveError::Table {
            source_name: path.display().to_string(),
            message: e.to_string(),
        })?;
        Self::parse_csv(&text, &path.display().to_string(), mirror)
    }

    /// Like [`from_csv_str`](Self::from_csv_str) for a body symmetric about its
    /// x–z plane (port–starboard): each row at heading β is also used at −β,
    /// with sway, roll and yaw sign-flipped (surge, heave, pitch unchanged).
    /// Rows at β ≡ 0 or π, and mirror images of headings that the file already
    /// gives, are not duplicated (the file's own rows win). Typical use: a
    /// table over 0…π.
    pub fn from_csv_str_mirrored(text: &str, name: &str) -> Result<Self> {
        Self::parse_csv(text, name, true)
    }

    /// Parse RAO CSV text. Header row with (any order, extra columns ignored):
    ///
    /// | column | meaning | unit |
    /// |---|---|---|
    /// | `dof` | `surge`, `sway`, `heave`, `roll`, `pitch`, `yaw` (or WAMIT mode 1…6) | – |
    /// | `omega_rad_s` | wave angular frequency ω | rad/s |
    /// | `heading_rad` | wave propagation direction β relative to body x | rad |
    /// | `amp` | |H|: m/m (surge, sway, heave) or rad/m (roll, pitch, yaw) | see left |
    /// | `phase_rad` | arg H, lead over the wave crest at the reference point, e^{+iωt} | rad |
    ///
    /// Each DOF present must give every combination of its ω and heading values.
    /// `#` starts a comment line.
    pub fn from_csv_str(text: &str, name: &str) -> Result<Self> {
        Self::parse_csv(text, name, false)
    }

    fn parse_csv(text: &str, name: &str, mirror: bool) -> Result<Self> {
        let err = |m: String| WaveError::Table {
            source_name: name.to_string(),
            message: m,
        };
        let mut rdr = csv::ReaderBuilder::new()
            .comment(Some(b'#'))
            .trim(csv::Trim::All)
            .from_reader(text.as_bytes());
        let headers = rdr
            .headers()
            .map_err(|e| err(format!("header: {e}")))?
            .clone();
        let want = ["dof", "omega_rad_s", "heading_rad", "amp", "phase_rad"];
        let mut idx = [0usize; 5];
        for (k, w) in want.iter().enumerate() {
            idx[k] = headers.iter().position(|h| h == *w).ok_or_else(|| {
                err(format!(
                    "missing column `{w}` (required: {})",
                    want.join(", ")
                ))
            })?;
        }
        // rows per dof: (heading, omega, H)
        let mut rows: [Vec<(f64, f64, Complex)>; 6] = Default::default();
        for rec in rdr.records() {
            let rec = rec.map_err(|e| err(e.to_string()))?;
            let line = rec.position().map(|p| p.line()).unwrap_or(0);
            let field = |k: usize| rec.get(idx[k]).unwrap_or("");
            let dof = Dof::parse(field(0)).ok_or_else(|| {
                err(format!(
                    "line {line}: unknown dof `{}` (surge|sway|heave|roll|pitch|yaw)",
                    field(0)
                ))
            })?;
            let mut num = [0.0; 4];
            for k in 1..5 {
                let v: f64 = field(k).parse().map_err(|_| {
                    err(format!(
                        "line {line}: column `{}`: `{}` is not a number",
                        want[k],
                        field(k)
                    ))
                })?;
                if !v.is_finite() {
                    return Err(err(format!(
                        "line {line}: column `{}` is not finite",
                        want[k]
                    )));
                }
                num[k - 1] = v;
            }
            let [omega, heading, amp, phase] = num;
            if omega <= 0.0 {
                return Err(err(format!(
                    "line {line}: omega_rad_s = {omega}: allowed omega_rad_s > 0"
                )));
            }
            if amp < 0.0 {
                return Err(err(format!("line {line}: amp = {amp}: allowed amp >= 0")));
            }
            rows[dof.index()].push((heading, omega, Complex::from_polar(amp, phase)));
        }
        if mirror {
            let two_pi = 2.0 * std::f64::consts::PI;
            let same = |a: f64, b: f64| {
                let d = (a - b).rem_euclid(two_pi);
                d.min(two_pi - d) <= 1e-9
            };
            for dof in Dof::ALL {
                let sign = match dof {
                    Dof::Sway | Dof::Roll | Dof::Yaw => -1.0,
                    _ => 1.0,
                };
                let r = &mut rows[dof.index()];
                let Some(h_min) = r.iter().map(|x| x.0).reduce(f64::min) else {
                    continue;
                };
                let mut given: Vec<f64> = r.iter().map(|x| x.0).collect();
                given.sort_by(f64::total_cmp);
                given.dedup();
                let extra: Vec<(f64, f64, Complex)> = r
                    .iter()
                    .filter(|&&(h, _, _)| !given.iter().any(|&g| same(g, -h)))
                    .map(|&(h, w, v)| {
                        let m = h_min + (-h - h_min).rem_euclid(two_pi);
                        (m, w, v.scale(sign))
                    })
                    .collect();
                r.extend(extra);
            }
        }
        let mut set = RaoSet::new();
        for dof in Dof::ALL {
            let r = &rows[dof.index()];
            if r.is_empty() {
                continue;
            }
            let mut om: Vec<f64> = r.iter().map(|x| x.1).collect();
            let mut hd: Vec<f64> = r.iter().map(|x| x.0).collect();
            om.sort_by(f64::total_cmp);
            om.dedup();
            hd.sort_by(f64::total_cmp);
            hd.dedup();
            let hint = degree_hint(&hd);
            let mut vals = vec![None; om.len() * hd.len()];
            for &(h, w, v) in r {
                let hi = hd.partition_point(|&x| x < h);
                let wi = om.partition_point(|&x| x < w);
                let slot = &mut vals[hi * om.len() + wi];
                if slot.is_some() {
                    return Err(err(format!(
                        "dof {}: duplicate row omega_rad_s {w}, heading_rad {h}{hint}",
                        dof.name()
                    )));
                }
                *slot = Some(v);
            }
            let missing: Vec<String> = vals
                .iter()
                .enumerate()
                .filter(|(_, v)| v.is_none())
                .map(|(k, _)| {
                    format!(
                        "(omega_rad_s {}, heading_rad {})",
                        om[k % om.len()],
                        hd[k / om.len()]
                    )
                })
                .collect();
            if !missing.is_empty() {
                let shown = missing.len().min(5);
                return Err(err(format!(
                    "dof {}: {} rows but {} omega x {} heading values: grid must be complete; missing {}{}{hint}",
                    dof.name(),
                    r.len(),
                    om.len(),
                    hd.len(),
                    missing[..shown].join(", "),
                    if missing.len() > shown {
                        format!(" and {} more", missing.len() - shown)
                    } else {
                        String::new()
                    }
                )));
            }
            let vals: Vec<Complex> = vals.into_iter().flatten().collect();
            let table = RaoTable::new(om, hd, vals).map_err(|e| match e {
                WaveError::Table { message, .. } => {
                    err(format!("dof {}: {message}{hint}", dof.name()))
                }
                other => other,
            })?;
            set.insert(dof, table);
        }
        if set.tables.iter().all(Option::is_none) {
            return Err(err("no data rows".into()));
        }
        Ok(set)
    }

    /// Write the set as CSV in the format read by [`RaoSet::from_csv_str`]
    /// (shortest round-trip float formatting, so reading it back is exact up to
    /// the polar ↔ Cartesian conversion).
    pub fn to_csv_string(&self) -> String {
        let mut s = String::from("dof,omega_rad_s,heading_rad,amp,phase_rad\n");
        for dof in Dof::ALL {
            if let Some(t) = self.get(dof) {
                for (hi, &h) in t.heading.iter().enumerate() {
                    for (wi, &w) in t.omega.iter().enumerate() {
                        let v = t.node(hi, wi);
                        s.push_str(&format!("{},{w},{h},{},{}\n", dof.name(), v.abs(), v.arg()));
                    }
                }
            }
        }
        s
    }
}

/// A hint appended to RAO-table errors when the headings look like degrees
/// (some |heading_rad| beyond 2π); empty otherwise.
fn degree_hint(headings: &[f64]) -> String {
    let two_pi = 2.0 * std::f64::consts::PI;
    let max = headings.iter().fold(0.0_f64, |m, h| m.max(h.abs()));
    if max > two_pi * (1.0 + 1e-9) {
        format!(
            " (heading_rad values reach {max}: they look like degrees; heading_rad is in radians, multiply degrees by π/180)"
        )
    } else {
        String::new()
    }
}

/// One mode of a parametric platform: a linear mass–spring–damper driven by
/// a wave excitation that follows the wave (heave), its slope (roll, pitch) or
/// its horizontal particle motion (surge, sway) and rolls off at short waves:
///
/// `H(ω, β) = G · K(ω, β) · F(k, β) · exp(−ω² d / g) / (1 − r² + 2iζr)`, r = ω Tn / 2π,
///
/// where K = 1 for heave, `K = −i (ω²/g) sin β` for roll and `K = i (ω²/g) cos β`
/// for pitch (the deep-water wave slope k = ω²/g seen by a small body that
/// follows the surface), and `exp(−ω² d/g) = e^{−k d}` is the Froude–Krylov
/// pressure decay down to an effective excitation depth d [m].
///
/// **Surge and sway** (compliant mooring): the deep-water horizontal particle
/// displacement along the propagation direction is `ξ = Re(−i a e^{iωt})`
/// (velocity in phase with the crest, displacement a quarter period behind it,
/// same e^{+iωt} convention as heave/pitch above), so its x and y components are
/// `−i cos β` and `−i sin β` per metre of wave amplitude. The body is a mass on a
/// soft mooring spring driven by the fluid acceleration (m ẍ + c ẋ + k x = m ξ̈),
/// i.e. the high-pass factor `−r² / (1 − r² + 2iζr)`: → 1 (free floating, follows
/// the particle motion) well above the surge natural frequency, ∝ r² (held by the
/// mooring) below it. In the formula above this is
/// `K = i r² cos β` (surge) and `K = i r² sin β` (sway), with the same e^{−k d}
/// depth attenuation (d = effective depth of the displaced volume) and G = 1.
/// Yaw is not modelled (zero response).
///
/// **Hull-size (wave-averaging) factor F.** A point body (F = 1, `length_m` =
/// `beam_m` = 0) feels the wave at the reference point only. A box of
/// waterplane L × B (`length_m` along x, `beam_m` along y, centred on the
/// reference point) integrates the undisturbed Froude–Krylov pressure
/// `p ∝ e^{−ik(x cos β + y sin β)}` over its waterplane, and the excitation is
/// multiplied by the ratio of that integral to its point-body (k → 0) value.
/// With the projected half-lengths `x = k L cos β / 2`, `y = k B sin β / 2`
/// (the integral separates for a rectangle):
///
/// * heave (force ∝ ∫∫ p dA): `S(x) S(y)`, `S(u) = sin u / u`;
/// * pitch (moment ∝ ∫∫ x p dA, relative to the hydrostatic `k L³ B / 12`):
///   `P(x) S(y)`, `P(u) = 3 (sin u − u cos u) / u³`;
/// * roll: `P(y) S(x)`;
/// * surge, sway (pressure difference across the end / side walls of the
///   box, relative to the small-body value): `S(x) S(y)`, the same as heave.
///
/// Derivation: `∫_{−L/2}^{L/2} e^{−iqx} dx = L S(qL/2)` and
/// `∫_{−L/2}^{L/2} x e^{−iqx} dx = −i (q L³/12) P(qL/2)`; these are the
/// Froude–Krylov wave-length/hull-length cancellation factors, derived here
/// for a rectangular waterplane and the undisturbed incident-wave pressure
/// (the Froude–Krylov approximation as in Newman, *Marine Hydrodynamics*,
/// 1977, and Faltinsen, *Sea Loads on Ships and Offshore Structures*, 1990;
/// section numbers not checked). Both → 1 as kL → 0;
/// S has its first zero at kL = 2π (L = λ), P at u = 4.4934 (tan u = u),
/// kL = 8.987 (L ≈ 1.43 λ); both change sign beyond (phase reversal). The
/// factor is real, so it changes only the amplitude (and the sign) of H.
/// Diffraction and radiation are not in this factor; they enter only through
/// ζ. See [`box_heave_factor`] and [`box_slope_factor`].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParametricMode {
    /// Undamped natural period Tn [s] (> 0).
    pub natural_period_s: f64,
    /// Damping ratio ζ [-] (0.01 ≤ ζ < 2, [`DAMPING_RATIO_MIN`]).
    pub damping_ratio: f64,
    /// Static gain G [-]: 1 = follows the wave (heave) or its slope (roll/pitch) at ω → 0.
    /// In [0, 10] ([`STATIC_GAIN_MAX`]).
    pub static_gain: f64,
    /// Effective excitation depth d [m] (≥ 0) of the short-wave roll-off e^{−ω²d/g}.
    pub rolloff_depth_m: f64,
    /// Waterplane length L [m] (≥ 0) along the body x axis for the hull-size
    /// averaging factor (see above); 0 = point body in x.
    pub length_m: f64,
    /// Waterplane beam B [m] (≥ 0) along the body y axis; 0 = point body in y.
    pub beam_m: f64,
}

/// Heave / surge wave-averaging factor of a box side: `sin u / u` (1 at u = 0),
/// u = k L / 2 with the length L projected on the wave direction. First zero
/// at u = π (kL = 2π).
pub fn box_heave_factor(u: f64) -> f64 {
    if u.abs() < 1e-4 {
        1.0 - u * u / 6.0
    } else {
        let (s, _) = fmath::sin_cos(u);
        s / u
    }
}

/// Pitch / roll wave-slope averaging factor of a box side:
/// `3 (sin u − u cos u) / u³` (1 at u = 0), the first moment ∫ x e^{−i2ux/L} dx
/// over the length relative to its small-u value. First zero at u = 4.4934
/// (tan u = u, kL = 8.987).
pub fn box_slope_factor(u: f64) -> f64 {
    if u.abs() < 1e-2 {
        // Taylor: 1 − u²/10 + u⁴/280
        let u2 = u * u;
        1.0 - u2 / 10.0 + u2 * u2 / 280.0
    } else {
        let (s, c) = fmath::sin_cos(u);
        3.0 * (s - u * c) / (u * u * u)
    }
}

/// Smallest [`ParametricMode::damping_ratio`] accepted [-]. Assumed: the
/// response at resonance is G/(2ζ), unbounded as ζ → 0 (ζ = 1e-300 was
/// accepted: 5·10²⁹⁹ G for a wave at the natural period); at 0.01 it is 50 G,
/// five times the lightest preset's (spar, ζ = 0.05) — room for studies of
/// lightly damped modes, none for a deck that leaves the sea by kilometres.
pub const DAMPING_RATIO_MIN: f64 = 0.01;

/// Largest [`ParametricMode::static_gain`] accepted [-]. Assumed: a floating
/// body follows the wave (heave) and its slope (roll, pitch) at long waves,
/// G = 1 (every preset); 10× leaves room for sensitivity studies, while
/// G = 1e300 moved the deck by 1e300 m and ended in a meaningless failed
/// landing instead of an error (heave is not covered by the small-angle rule).
pub const STATIC_GAIN_MAX: f64 = 10.0;

impl ParametricMode {
    /// Check the parameters; errors name the field.
    pub fn validate(&self) -> Result<()> {
        // upper bound assumed: beyond any moored platform's mode (slow-drift
        // surge/sway 100-300 s); at 1e300 s the response is inf/inf = NaN
        check(
            "natural_period_s",
            self.natural_period_s,
            "0 < natural_period_s <= 1e4 s",
            self.natural_period_s > 0.0 && self.natural_period_s <= 1e4,
        )?;
        // lower bound assumed (DAMPING_RATIO_MIN): as ζ → 0 the resonant
        // response 1/(2ζ) is unbounded
        check(
            "damping_ratio",
            self.damping_ratio,
            "0.01 <= damping_ratio < 2",
            self.damping_ratio >= DAMPING_RATIO_MIN && self.damping_ratio < 2.0,
        )?;
        check(
            "static_gain",
            self.static_gain,
            "0 <= static_gain <= 10",
            (0.0..=STATIC_GAIN_MAX).contains(&self.static_gain),
        )?;
        check(
            "rolloff_depth_m",
            self.rolloff_depth_m,
            "rolloff_depth_m >= 0",
            self.rolloff_depth_m >= 0.0,
        )?;
        check(
            "length_m",
            self.length_m,
            "length_m >= 0",
            self.length_m >= 0.0,
        )?;
        check("beam_m", self.beam_m, "beam_m >= 0", self.beam_m >= 0.0)?;
        Ok(())
    }

    /// H(ω, β) for this mode acting as `dof` (surge, sway, heave, roll and pitch
    /// are modelled; yaw returns zero).
    pub fn eval(&self, dof: Dof, omega: f64, beta: f64) -> Complex {
        if omega <= 0.0 {
            return Complex::ZERO;
        }
        let k = omega * omega / G;
        let (sb, cb) = fmath::sin_cos(beta);
        let r = omega * self.natural_period_s / (2.0 * std::f64::consts::PI);
        let excitation = match dof {
            Dof::Surge => Complex::new(0.0, r * r * cb),
            Dof::Sway => Complex::new(0.0, r * r * sb),
            Dof::Heave => Complex::ONE,
            Dof::Roll => Complex::new(0.0, -k * sb),
            Dof::Pitch => Complex::new(0.0, k * cb),
            Dof::Yaw => return Complex::ZERO,
        };
        // projected half-lengths k L cos β / 2, k B sin β / 2
        let ux = 0.5 * k * self.length_m * cb;
        let uy = 0.5 * k * self.beam_m * sb;
        let size = match dof {
            Dof::Pitch => box_slope_factor(ux) * box_heave_factor(uy),
            Dof::Roll => box_slope_factor(uy) * box_heave_factor(ux),
            _ => box_heave_factor(ux) * box_heave_factor(uy),
        };
        let denom = Complex::new(1.0 - r * r, 2.0 * self.damping_ratio * r);
        let roll_off = fmath::exp(-k * self.rolloff_depth_m);
        (excitation / denom).scale(self.static_gain * roll_off * size)
    }
}

/// A parametric platform: optional surge, sway, heave, roll and pitch modes
/// (yaw is not modelled).
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParametricPlatform {
    /// Surge mode (compliant mooring; see [`ParametricMode`]).
    pub surge: Option<ParametricMode>,
    /// Sway mode (compliant mooring; see [`ParametricMode`]).
    pub sway: Option<ParametricMode>,
    /// Heave mode.
    pub heave: Option<ParametricMode>,
    /// Roll mode.
    pub roll: Option<ParametricMode>,
    /// Pitch mode.
    pub pitch: Option<ParametricMode>,
}

impl ParametricPlatform {
    /// H_dof(ω, β).
    pub fn eval(&self, dof: Dof, omega: f64, beta: f64) -> Complex {
        let m = match dof {
            Dof::Surge => self.surge,
            Dof::Sway => self.sway,
            Dof::Heave => self.heave,
            Dof::Roll => self.roll,
            Dof::Pitch => self.pitch,
            _ => None,
        };
        m.map_or(Complex::ZERO, |m| m.eval(dof, omega, beta))
    }

    /// Validate every mode.
    pub fn validate(&self) -> Result<()> {
        for m in [self.surge, self.sway, self.heave, self.roll, self.pitch]
            .into_iter()
            .flatten()
        {
            m.validate()?;
        }
        Ok(())
    }
}

/// How the platform responds to waves.
#[allow(clippy::large_enum_variant)] // built once per PlatformMotion
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum ResponseModel {
    /// Parametric mass–spring–damper modes (presets in [`crate::PlatformPreset`]).
    Parametric(ParametricPlatform),
    /// Imported RAO tables.
    Table(RaoSet),
}

impl ResponseModel {
    /// H_dof(ω, β), ω [rad/s], β [rad] relative to the platform x axis.
    pub fn rao(&self, dof: Dof, omega: f64, beta: f64) -> Complex {
        match self {
            Self::Parametric(p) => p.eval(dof, omega, beta),
            Self::Table(t) => t.eval(dof, omega, beta),
        }
    }

    /// [`ResponseModel::rao`] of every DOF at every point `(ω_k, β_k)`,
    /// indexed by [`Dof::index`] (tables: [`RaoSet::eval_points`]).
    pub fn rao_points(&self, points: &[(f64, f64)]) -> [Vec<Complex>; 6] {
        match self {
            Self::Table(t) => t.eval_points(points),
            Self::Parametric(_) => Dof::ALL.map(|dof| {
                points
                    .iter()
                    .map(|&(omega, beta)| self.rao(dof, omega, beta))
                    .collect()
            }),
        }
    }
}
