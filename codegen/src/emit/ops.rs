use std::fmt;
use std::ops::AddAssign;

/// Floating-point operations in emitted code, counted at emission.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct OpCount {
    /// Additions and subtractions.
    pub add: usize,
    /// Multiplications.
    pub mul: usize,
    /// Fused multiply-adds (`crate::fma_sum`: one instruction each where the target has FMA).
    pub fma: usize,
    /// Divisions.
    pub div: usize,
    /// `powi` calls.
    pub powi: usize,
    /// `sin`, `cos` or `sin_cos` calls.
    pub trig: usize,
    /// `sqrt` calls.
    pub sqrt: usize,
    /// Statements (`let` temporaries and output assignments).
    pub statements: usize,
}

impl OpCount {
    /// All arithmetic operations.
    pub fn total(&self) -> usize {
        self.add + self.mul + self.fma + self.div + self.powi + self.trig + self.sqrt
    }
}

impl AddAssign for OpCount {
    fn add_assign(&mut self, o: Self) {
        self.add += o.add;
        self.mul += o.mul;
        self.fma += o.fma;
        self.div += o.div;
        self.powi += o.powi;
        self.trig += o.trig;
        self.sqrt += o.sqrt;
        self.statements += o.statements;
    }
}

impl fmt::Display for OpCount {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} ops ({} add, {} mul, {} fma, {} div, {} powi, {} trig, {} sqrt), {} statements",
            self.total(),
            self.add,
            self.mul,
            self.fma,
            self.div,
            self.powi,
            self.trig,
            self.sqrt,
            self.statements
        )
    }
}
