//! Runtime dispatch of a hot loop to the widest SIMD instruction set the
//! CPU has ([`widest`]), with `pulp` doing the CPU detection and the
//! `target_feature` wrapping (no `unsafe` here).
//!
//! The loops given to it are written as plain scalar code over small
//! fixed arrays; compiled inside the dispatched function the compiler
//! vectorises them for that instruction set (AVX2 on a current x86-64, the
//! baseline SSE2 otherwise). Rust contracts no multiply and add into a
//! fused multiply-add and keeps every operation's order, so each
//! instruction set gives bitwise the same results: dispatch changes
//! speed, not numbers (waves' probe tests compare the dispatched fused
//! pass bit for bit with [`crate::phasor::PhasorClock::response`], which
//! is not dispatched).

/// A closure as a `pulp` operation.
struct Op<F>(F);

impl<R, F: FnOnce() -> R> pulp::WithSimd for Op<F> {
    type Output = R;

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) -> R {
        (self.0)()
    }
}

/// Runs `f`, compiled for the widest instruction set the CPU supports.
/// `f` should call only `#[inline(always)]` code, or the called code is
/// compiled for the baseline.
#[inline(always)]
pub fn widest<R>(f: impl FnOnce() -> R) -> R {
    pulp::Arch::new().dispatch(Op(f))
}
