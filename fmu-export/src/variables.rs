//! Variable metadata: the single source of truth for value references, types,
//! causality/variability, start values and units. Both the binary (the generic
//! FMI layer) and `modelDescription.xml` are derived from one `&'static [Variable]`.

/// Declared `min` of a Real whose allowed range is open at zero ("> 0"): the
/// smallest positive normal double (2.2250738585072014e-308), so the declared
/// [min, max] is the accepted set (the setters reject anything below it,
/// including the subnormals a "> 0" check would let through).
pub const MIN_POSITIVE: f64 = f64::MIN_POSITIVE;

/// FMI 2.0 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
}

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI 2.0 `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// Scalar type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

/// A start value (its variant must match the variable's [`VarType`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(&'static str),
}

/// One scalar variable of the model.
///
/// Build tables in `const` context with the builder methods:
/// ```
/// use elektrail_fmu::Variable;
/// const VARS: &[Variable] = &[
///     Variable::real("k", 1).parameter().start_real(4.0).unit("N/m").min(0.0)
///         .description("spring stiffness"),
///     Variable::real("x", 2).output().unit("m").description("position"),
/// ];
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variable {
    pub name: &'static str,
    pub value_reference: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    /// `None`: FMI default for the causality/variability combination.
    pub initial: Option<Initial>,
    pub start: Option<Start>,
    /// Unit (Real only); every unit used is listed in `UnitDefinitions`.
    pub unit: Option<&'static str>,
    /// Inclusive bounds (Real and Integer; Integer bounds are stored as f64),
    /// enforced by fmi2SetReal/fmi2SetInteger and written to the XML.
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: &'static str,
    /// Outputs only: value references of the inputs this output depends on at a
    /// communication point (`ModelStructure/Outputs/Unknown/@dependencies`).
    /// `None`: not declared (a master must assume every input); `Some(&[])`:
    /// depends on no input (no direct feedthrough).
    pub dependencies: Option<&'static [u32]>,
}

impl Variable {
    const fn new(name: &'static str, vr: u32, ty: VarType) -> Self {
        Variable {
            name,
            value_reference: vr,
            ty,
            causality: Causality::Local,
            variability: Variability::Continuous,
            initial: None,
            start: None,
            unit: None,
            min: None,
            max: None,
            description: "",
            dependencies: None,
        }
    }
    pub const fn real(name: &'static str, vr: u32) -> Self {
        Self::new(name, vr, VarType::Real)
    }
    pub const fn integer(name: &'static str, vr: u32) -> Self {
        Self::new(name, vr, VarType::Integer).discrete()
    }
    pub const fn boolean(name: &'static str, vr: u32) -> Self {
        Self::new(name, vr, VarType::Boolean).discrete()
    }
    pub const fn string(name: &'static str, vr: u32) -> Self {
        Self::new(name, vr, VarType::String).discrete()
    }
    /// Fixed parameter (settable only before `fmi2ExitInitializationMode`), initial = exact.
    pub const fn parameter(mut self) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Fixed;
        self.initial = Some(Initial::Exact);
        self
    }
    /// Tunable parameter (also settable between steps), initial = exact.
    pub const fn tunable_parameter(mut self) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Tunable;
        self.initial = Some(Initial::Exact);
        self
    }
    /// Fixed calculated parameter (computed in initialization mode).
    pub const fn calculated_parameter(mut self) -> Self {
        self.causality = Causality::CalculatedParameter;
        self.variability = Variability::Fixed;
        self.initial = Some(Initial::Calculated);
        self
    }
    /// Input (needs a start value). Real inputs are continuous, others discrete.
    pub const fn input(mut self) -> Self {
        self.causality = Causality::Input;
        self.initial = None;
        self
    }
    /// Output, initial = calculated (no start value).
    pub const fn output(mut self) -> Self {
        self.causality = Causality::Output;
        self.initial = Some(Initial::Calculated);
        self
    }
    pub const fn local(mut self) -> Self {
        self.causality = Causality::Local;
        self.initial = Some(Initial::Calculated);
        self
    }
    pub const fn discrete(mut self) -> Self {
        self.variability = Variability::Discrete;
        self
    }
    pub const fn continuous(mut self) -> Self {
        self.variability = Variability::Continuous;
        self
    }
    pub const fn initial(mut self, initial: Initial) -> Self {
        self.initial = Some(initial);
        self
    }
    pub const fn start_real(mut self, v: f64) -> Self {
        self.start = Some(Start::Real(v));
        self
    }
    pub const fn start_integer(mut self, v: i32) -> Self {
        self.start = Some(Start::Integer(v));
        self
    }
    pub const fn start_boolean(mut self, v: bool) -> Self {
        self.start = Some(Start::Boolean(v));
        self
    }
    pub const fn start_string(mut self, v: &'static str) -> Self {
        self.start = Some(Start::String(v));
        self
    }
    pub const fn unit(mut self, unit: &'static str) -> Self {
        self.unit = Some(unit);
        self
    }
    pub const fn min(mut self, v: f64) -> Self {
        self.min = Some(v);
        self
    }
    pub const fn max(mut self, v: f64) -> Self {
        self.max = Some(v);
        self
    }
    pub const fn description(mut self, d: &'static str) -> Self {
        self.description = d;
        self
    }
    /// Outputs: the inputs (value references) this output depends on directly;
    /// `&[]` declares no direct feedthrough from any input.
    pub const fn depends_on(mut self, inputs: &'static [u32]) -> Self {
        self.dependencies = Some(inputs);
        self
    }

    /// `x` is a value this variable may hold: finite and inside its declared
    /// `[min, max]`. The one check behind fmi2SetReal/fmi2SetInteger, a
    /// restored state's parameters and inputs, and the inputs in a restored
    /// step log (review 4, F3: a replayed log was held to ±1e9 only).
    pub fn check_value(&self, x: f64) -> Result<(), String> {
        if !x.is_finite() {
            return Err(format!("value {x} is not finite"));
        }
        if self.min.is_some_and(|lo| x < lo) || self.max.is_some_and(|hi| x > hi) {
            return Err(format!(
                "value {x} outside [{}, {}]",
                self.min.map_or("-inf".into(), crate::xml::fmt_real),
                self.max.map_or("inf".into(), crate::xml::fmt_real)
            ));
        }
        Ok(())
    }

    /// The effective `initial` (explicit, or the FMI 2.0 default for the combination).
    pub fn effective_initial(&self) -> Option<Initial> {
        if let Some(i) = self.initial {
            return Some(i);
        }
        match (self.causality, self.variability) {
            (Causality::Input, _) => None,
            (Causality::Parameter, _) => Some(Initial::Exact),
            (Causality::CalculatedParameter, _) => Some(Initial::Calculated),
            (_, Variability::Constant) => Some(Initial::Exact),
            _ => Some(Initial::Calculated),
        }
    }

    /// FMI 2.0 CS rule: may this variable be set in the given phase?
    pub fn settable_in(&self, phase: SetPhase) -> bool {
        if self.variability == Variability::Constant {
            return false;
        }
        let init = self.effective_initial();
        match phase {
            SetPhase::Instantiated => {
                self.causality == Causality::Input
                    || matches!(init, Some(Initial::Exact) | Some(Initial::Approx))
            }
            SetPhase::InitializationMode => {
                self.causality == Causality::Input || init == Some(Initial::Exact)
            }
            SetPhase::StepComplete => {
                self.causality == Causality::Input
                    || (self.causality == Causality::Parameter
                        && self.variability == Variability::Tunable)
            }
        }
    }
}

/// [`Variable::check_value`] of the variable with value reference `vr` in
/// `vars`, the message naming it.
pub fn check_declared(vars: &[Variable], vr: u32, x: f64) -> Result<(), String> {
    let v = vars
        .iter()
        .find(|v| v.value_reference == vr)
        .ok_or_else(|| format!("no variable with value reference {vr}"))?;
    v.check_value(x).map_err(|e| format!("'{}': {e}", v.name))
}

/// The phases in which fmi2SetXXX is allowed at all.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SetPhase {
    Instantiated,
    InitializationMode,
    StepComplete,
}

fn valid_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    match chars.next() {
        Some(c) if c.is_ascii_alphabetic() || c == '_' => {}
        _ => return false,
    }
    chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// `structured` naming convention (subset): identifiers separated by `.`,
/// each optionally followed by `[n]` array indices.
pub fn valid_structured_name(name: &str) -> bool {
    !name.is_empty()
        && name.split('.').all(|part| {
            let (ident, rest) = match part.find('[') {
                Some(i) => (&part[..i], &part[i..]),
                None => (part, ""),
            };
            if !valid_identifier(ident) {
                return false;
            }
            let mut rest = rest;
            while !rest.is_empty() {
                let Some(end) = rest.find(']') else {
                    return false;
                };
                if !rest.starts_with('[')
                    || end < 2
                    || !rest[1..end].chars().all(|c| c.is_ascii_digit())
                {
                    return false;
                }
                rest = &rest[end + 1..];
            }
            true
        })
}

/// Check a variable table against the FMI 2.0 rules the XML schema and the
/// standard's causality/variability/initial tables impose. Returns every problem.
pub fn validate_table(vars: &[Variable]) -> Result<(), Vec<String>> {
    use std::collections::HashSet;
    let mut problems = Vec::new();
    let mut names = HashSet::new();
    let mut vrs = HashSet::new();
    for v in vars {
        let n = v.name;
        if !names.insert(n) {
            problems.push(format!("{n}: duplicate name"));
        }
        if !vrs.insert(v.value_reference) {
            problems.push(format!(
                "{n}: duplicate value reference {} (aliases are not supported)",
                v.value_reference
            ));
        }
        if !valid_structured_name(n) {
            problems.push(format!("{n}: not a valid structured name"));
        }
        let start_ty = v.start.map(|s| match s {
            Start::Real(_) => VarType::Real,
            Start::Integer(_) => VarType::Integer,
            Start::Boolean(_) => VarType::Boolean,
            Start::String(_) => VarType::String,
        });
        if let Some(t) = start_ty {
            if t != v.ty {
                problems.push(format!(
                    "{n}: start value type {t:?} != variable type {:?}",
                    v.ty
                ));
            }
        }
        if let Some(Start::Real(x)) = v.start {
            if !x.is_finite() {
                problems.push(format!("{n}: start value must be finite"));
            }
        }
        if v.unit.is_some() && v.ty != VarType::Real {
            problems.push(format!("{n}: unit only allowed on Real"));
        }
        if (v.min.is_some() || v.max.is_some()) && !matches!(v.ty, VarType::Real | VarType::Integer)
        {
            problems.push(format!("{n}: min/max only allowed on Real/Integer"));
        }
        if let (Some(lo), Some(hi)) = (v.min, v.max) {
            if lo > hi {
                problems.push(format!("{n}: min > max"));
            }
        }
        let sval = match v.start {
            Some(Start::Real(x)) => Some(x),
            Some(Start::Integer(i)) => Some(i as f64),
            _ => None,
        };
        if let Some(x) = sval {
            if v.min.is_some_and(|lo| x < lo) || v.max.is_some_and(|hi| x > hi) {
                problems.push(format!("{n}: start value outside [min, max]"));
            }
        }
        if v.ty != VarType::Real && v.variability == Variability::Continuous {
            problems.push(format!("{n}: only Real variables can be continuous"));
        }
        // Causality x variability (FMI 2.0 table, section 2.2.7)
        use Causality as C;
        use Variability as V;
        let ok = match (v.causality, v.variability) {
            (C::Parameter, V::Fixed | V::Tunable) => true,
            (C::Parameter, _) => false,
            (C::CalculatedParameter, V::Fixed | V::Tunable) => true,
            (C::CalculatedParameter, _) => false,
            (C::Input, V::Discrete | V::Continuous) => true,
            (C::Input, _) => false,
            (C::Output, V::Constant | V::Discrete | V::Continuous) => true,
            (C::Output, _) => false,
            (C::Local, _) => true,
        };
        if !ok {
            problems.push(format!(
                "{n}: causality {:?} with variability {:?} is not allowed",
                v.causality, v.variability
            ));
        }
        // initial rules
        let init = v.effective_initial();
        let init_ok = match (v.causality, init) {
            (C::Input, None) => true,
            (C::Input, Some(_)) => false,
            (C::Parameter, Some(Initial::Exact)) => true,
            (C::Parameter, _) => false,
            (C::CalculatedParameter, Some(Initial::Calculated | Initial::Approx)) => true,
            (C::CalculatedParameter, _) => false,
            (_, Some(Initial::Exact)) => true,
            (_, Some(_)) => v.variability != V::Constant,
            (_, None) => false,
        };
        if !init_ok {
            problems.push(format!("{n}: initial {init:?} not allowed here"));
        }
        let needs_start =
            v.causality == C::Input || matches!(init, Some(Initial::Exact | Initial::Approx));
        if let Some(deps) = v.dependencies {
            if v.causality != C::Output {
                problems.push(format!("{n}: dependencies are only declared on outputs"));
            }
            for d in deps {
                match vars.iter().find(|w| w.value_reference == *d) {
                    Some(w) if w.causality == C::Input => {}
                    Some(w) => problems.push(format!("{n}: dependency {} is not an input", w.name)),
                    None => {
                        problems.push(format!("{n}: dependency on unknown value reference {d}"))
                    }
                }
            }
            let mut sorted = deps.to_vec();
            sorted.sort_unstable();
            sorted.dedup();
            if sorted.len() != deps.len() {
                problems.push(format!("{n}: duplicate dependency"));
            }
        }
        if needs_start && v.start.is_none() {
            problems.push(format!("{n}: start value required"));
        }
        if !needs_start && v.start.is_some() {
            problems.push(format!(
                "{n}: start value not allowed with initial=calculated"
            ));
        }
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(problems)
    }
}

/// Check that `M::new(None)` holds exactly the start values of the table
/// (the binary's defaults and the XML must agree). Returns every mismatch.
pub fn check_start_values<M: crate::CoSimModel>() -> Result<(), Vec<String>> {
    let m = M::new(None);
    let mut problems = Vec::new();
    for v in M::variables() {
        let r = v.value_reference;
        let ok = match v.start {
            None => continue,
            Some(Start::Real(x)) => m
                .get_real(r)
                .map(|y| (y.to_bits() == x.to_bits(), y.to_string())),
            Some(Start::Integer(x)) => m.get_integer(r).map(|y| (y == x, y.to_string())),
            Some(Start::Boolean(x)) => m.get_boolean(r).map(|y| (y == x, y.to_string())),
            Some(Start::String(x)) => m.get_string(r).map(|y| (y == x, y)),
        };
        match ok {
            Ok((true, _)) => {}
            Ok((false, got)) => problems.push(format!(
                "{}: start {:?} in the table, but M::new() has {got}",
                v.name, v.start
            )),
            Err(e) => problems.push(format!("{}: cannot read start value: {e}", v.name)),
        }
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(problems)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn structured_names() {
        assert!(valid_structured_name("carriage.x"));
        assert!(valid_structured_name("a.b[1].c[2][3]"));
        assert!(!valid_structured_name("1a"));
        assert!(!valid_structured_name("a..b"));
        assert!(!valid_structured_name("a[x]"));
        assert!(!valid_structured_name(""));
    }
    #[test]
    fn rules() {
        let ok = [
            Variable::real("p", 0).parameter().start_real(1.0),
            Variable::real("u", 1).input().start_real(0.0),
            Variable::real("y", 2).output(),
        ];
        validate_table(&ok).unwrap();
        let bad = [
            Variable::real("p", 0).parameter(),
            Variable::real("y", 0).output().start_real(1.0),
            Variable::integer("i", 3)
                .input()
                .continuous()
                .start_integer(1),
        ];
        let e = validate_table(&bad).unwrap_err();
        assert_eq!(e.len(), 4, "{e:?}");
        let deps = [
            Variable::real("u", 1).input().start_real(0.0),
            Variable::real("p", 2).parameter().start_real(1.0),
            Variable::real("y", 3).output().depends_on(&[1]),
            Variable::real("z", 4).output().depends_on(&[]),
        ];
        validate_table(&deps).unwrap();
        let bad_deps = [
            Variable::real("u", 1).input().start_real(0.0),
            Variable::real("p", 2)
                .parameter()
                .start_real(1.0)
                .depends_on(&[1]),
            Variable::real("y", 3).output().depends_on(&[2, 9, 1, 1]),
        ];
        let e = validate_table(&bad_deps).unwrap_err();
        assert_eq!(e.len(), 4, "{e:?}");
    }
}
