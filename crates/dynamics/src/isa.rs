//! Which instruction set the hot kernels run on, detected once per process.
//!
//! A kernel that pays for it is compiled twice from one source: for the
//! baseline target (SSE2 on x86-64, what a plain `cargo build --release`
//! targets) and with AVX2 enabled, chosen at run time. Both builds perform
//! the same IEEE operations in the same order (no FMA: neither build
//! enables it, and Rust never contracts a multiply and an add), so the
//! results are the same bits on every CPU; AVX2 only gives the three-operand
//! VEX forms (fewer register copies) and wider registers.

use std::sync::atomic::{AtomicU8, Ordering};

/// An instruction set a kernel is compiled for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Isa {
    /// The build's baseline target features.
    Baseline,
    /// x86-64 with AVX2 (made only where the CPU has it).
    #[cfg(target_arch = "x86_64")]
    Avx2,
}

/// 0: not yet detected; 1: baseline; 2: AVX2.
static DETECTED: AtomicU8 = AtomicU8::new(0);

impl Isa {
    /// The best instruction set this CPU runs, detected on the first call
    /// and cached (one relaxed load afterwards).
    #[inline]
    pub(crate) fn detected() -> Isa {
        match DETECTED.load(Ordering::Relaxed) {
            1 => Isa::Baseline,
            #[cfg(target_arch = "x86_64")]
            2 => Isa::Avx2,
            _ => Self::detect(),
        }
    }

    #[cold]
    fn detect() -> Isa {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            DETECTED.store(2, Ordering::Relaxed);
            return Isa::Avx2;
        }
        DETECTED.store(1, Ordering::Relaxed);
        Isa::Baseline
    }

    /// Every instruction set this CPU runs, baseline first (the tests run
    /// a kernel on each and compare the bits).
    #[cfg(test)]
    pub(crate) fn available() -> Vec<Isa> {
        let mut v = vec![Isa::Baseline];
        #[cfg(target_arch = "x86_64")]
        if Isa::detected() == Isa::Avx2 {
            v.push(Isa::Avx2);
        }
        v
    }
}
