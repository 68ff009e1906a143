//! Little-endian, pointer-free byte encoding helpers for [`crate::CoSimModel::serialize`].
//! Floats are stored as their IEEE-754 bit patterns, so round trips are exact.

#[derive(Default, Debug, Clone)]
pub struct ByteWriter {
    pub bytes: Vec<u8>,
}

impl ByteWriter {
    pub fn new() -> Self {
        Self::default()
    }
    pub fn f64(&mut self, v: f64) -> &mut Self {
        self.bytes.extend_from_slice(&v.to_bits().to_le_bytes());
        self
    }
    pub fn u64(&mut self, v: u64) -> &mut Self {
        self.bytes.extend_from_slice(&v.to_le_bytes());
        self
    }
    pub fn i32(&mut self, v: i32) -> &mut Self {
        self.bytes.extend_from_slice(&v.to_le_bytes());
        self
    }
    pub fn u32(&mut self, v: u32) -> &mut Self {
        self.bytes.extend_from_slice(&v.to_le_bytes());
        self
    }
    pub fn u8(&mut self, v: u8) -> &mut Self {
        self.bytes.push(v);
        self
    }
    pub fn bool(&mut self, v: bool) -> &mut Self {
        self.u8(v as u8)
    }
    pub fn bytes(&mut self, b: &[u8]) -> &mut Self {
        self.u64(b.len() as u64);
        self.bytes.extend_from_slice(b);
        self
    }
    pub fn str(&mut self, s: &str) -> &mut Self {
        self.bytes(s.as_bytes())
    }
    pub fn finish(self) -> Vec<u8> {
        self.bytes
    }
}

/// Reader with bounds checking; every method fails with a message instead of panicking.
#[derive(Debug, Clone)]
pub struct ByteReader<'a> {
    data: &'a [u8],
    pos: usize,
}

impl<'a> ByteReader<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        ByteReader { data, pos: 0 }
    }
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        if self.data.len() - self.pos < n {
            return Err(format!(
                "serialized state truncated: need {n} bytes at offset {}, have {}",
                self.pos,
                self.data.len() - self.pos
            ));
        }
        let s = &self.data[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }
    pub fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_bits(self.u64()?))
    }
    pub fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().unwrap()))
    }
    pub fn i32(&mut self) -> Result<i32, String> {
        Ok(i32::from_le_bytes(self.take(4)?.try_into().unwrap()))
    }
    pub fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().unwrap()))
    }
    pub fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    pub fn bool(&mut self) -> Result<bool, String> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!("invalid boolean byte {b} in serialized state")),
        }
    }
    pub fn bytes(&mut self) -> Result<&'a [u8], String> {
        let n = self.u64()?;
        let n = usize::try_from(n).map_err(|_| "length overflow".to_string())?;
        self.take(n)
    }
    pub fn str(&mut self) -> Result<&'a str, String> {
        std::str::from_utf8(self.bytes()?).map_err(|e| format!("invalid UTF-8 in state: {e}"))
    }
    /// Fails unless every byte was consumed.
    pub fn finish(self) -> Result<(), String> {
        if self.pos == self.data.len() {
            Ok(())
        } else {
            Err(format!(
                "{} trailing bytes in serialized state",
                self.data.len() - self.pos
            ))
        }
    }
}

/// A restored step log — each doStep's `(currentCommunicationPoint, h)` in
/// order — against the layer's restored clock: the first step starts at
/// `start_time`, each next one where the previous ended (within
/// [`crate::abi::time_tolerance`], the drift fmi2DoStep accepts), and the
/// last ends exactly at `time` (the layer's clock is `t + h` of the last
/// successful step). `unlogged_tail`: steps after the model's end are not
/// logged (ElektRail's landing mode), so the clock may be later than the
/// log's end. An empty log: `time` = `start_time` (or later with `unlogged_tail`).
/// Errors name the step.
pub fn check_step_times(
    steps: impl IntoIterator<Item = (f64, f64)>,
    start_time: f64,
    time: f64,
    unlogged_tail: bool,
) -> Result<(), String> {
    use crate::abi::time_tolerance;
    let mut end = start_time;
    for (i, (t, h)) in steps.into_iter().enumerate() {
        if !(t.is_finite() && h.is_finite() && h > 0.0) {
            return Err(format!("step record {i}: t = {t}, h = {h}"));
        }
        if (t - end).abs() > time_tolerance(end) {
            return Err(format!(
                "step record {i} starts at t = {t}, but the previous step ended at {end} (startTime {start_time})"
            ));
        }
        end = t + h;
    }
    let ok = if unlogged_tail {
        time >= end - time_tolerance(end)
    } else {
        time.to_bits() == end.to_bits()
    };
    if !ok {
        return Err(format!(
            "the logged steps end at t = {end}, the state's time is {time}"
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::check_step_times;

    #[test]
    fn step_times_must_add_up() {
        let log = [(0.5, 0.1), (0.6, 0.2), (0.6 + 0.2, 0.05)];
        let end = 0.6 + 0.2 + 0.05;
        assert!(check_step_times(log, 0.5, end, false).is_ok());
        assert!(check_step_times(log, 0.5, end + 1e-6, false).is_err());
        assert!(check_step_times(log, 0.5, end + 1.0, true).is_ok());
        assert!(check_step_times(log, 0.5, end - 1e-6, true).is_err());
        assert!(check_step_times(log, 0.4, end, false).is_err());
        // a gap, an overlap
        assert!(check_step_times([(0.0, 0.1), (0.2, 0.1)], 0.0, 0.3, false).is_err());
        assert!(check_step_times([(0.0, 0.1), (0.05, 0.1)], 0.0, 0.15, false).is_err());
        // within the communication-point tolerance
        assert!(check_step_times(
            [(0.0, 0.1), (0.1 + 1e-13, 0.1)],
            0.0,
            0.1 + 1e-13 + 0.1,
            false
        )
        .is_ok());
        assert!(check_step_times([], 2.0, 2.0, false).is_ok());
        assert!(check_step_times([], 2.0, 2.5, false).is_err());
        assert!(check_step_times([(0.0, -0.1)], 0.0, -0.1, false).is_err());
    }
}
