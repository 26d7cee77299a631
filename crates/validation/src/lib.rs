//! Validation checks for liftsim's tests, and their log.
//!
//! A validation test compares what liftsim computes with an analytic
//! result, an independent implementation or a standard. Instead of a bare
//! `assert!(err < tol)` it calls [`check!`], which names the check, says
//! what it compares against, and asserts the measured error against the
//! tolerance as the bare `assert!` would. When the environment variable
//! [`LOG_ENV`] (`LIFTSIM_VALIDATION_LOG`) holds a file path, every
//! evaluation also appends one JSON line to that file ([`record`]);
//! `cargo xtask validate` runs the whole test suite that way and renders
//! the lines as `docs/validation.md`. The tests stay the single source of
//! truth: the document holds only what a test measured.
//!
//! ```
//! let computed = 2f64.sqrt();
//! let err = (computed * computed - 2.0).abs();
//! liftsim_validation::check!(
//!     id: "example.sqrt_two",
//!     what: "sqrt(2) squared",
//!     reference: "analytic: (sqrt 2)^2 = 2",
//!     unit: "absolute",
//!     measured: err,
//!     at_most: 1e-15,
//! );
//! ```
//!
//! Ids, descriptions, references and units are string literals, so a
//! cheap test can find every id in the sources without running them
//! (`xtask/tests/validation_doc.rs`). An id names one call site; a check
//! inside a loop is logged once per evaluation and the document shows the
//! worst value and the count.

mod json;
mod log;

pub use json::json_line;
pub use log::{LOG_ENV, append_line, record};

/// Which side of the limit passes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Bound {
    /// Passes when `measured <= limit` (an error and its tolerance).
    AtMost,
    /// Passes when `measured >= limit` (e.g. an observed convergence
    /// order against the required one).
    AtLeast,
}

impl Bound {
    /// `"<="` or `">="`, as written in the log and the document.
    pub fn symbol(self) -> &'static str {
        match self {
            Self::AtMost => "<=",
            Self::AtLeast => ">=",
        }
    }

    /// Whether `measured` passes against `limit`. NaN never passes.
    pub fn passes(self, measured: f64, limit: f64) -> bool {
        match self {
            Self::AtMost => measured <= limit,
            Self::AtLeast => measured >= limit,
        }
    }
}

/// One validation check: the static description of a call site of
/// [`check!`] (the macro fills it in).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Check {
    /// Unique id, dotted: `<crate>.<topic>.<quantity>`.
    pub id: &'static str,
    /// The package whose test runs the check (`CARGO_PKG_NAME`).
    pub package: &'static str,
    /// The source file of the call site.
    pub file: &'static str,
    /// The line of the call site.
    pub line: u32,
    /// What is measured, in a few words.
    pub what: &'static str,
    /// What it is compared against: the analytic formula, the independent
    /// implementation, or the standard and section.
    pub reference: &'static str,
    /// The unit of the measured value and the limit (`"relative"`, `"m"`,
    /// `"N"`, `"-"`, ...).
    pub unit: &'static str,
    /// Which side of the limit passes.
    pub bound: Bound,
}

impl Check {
    /// Evaluates the check: logs it when [`LOG_ENV`] is set and returns
    /// whether it passed. Panics only when the log is set but cannot be
    /// written (this runs in tests, where a lost record must not go
    /// unnoticed).
    pub fn evaluate(&self, measured: f64, limit: f64) -> bool {
        let passed = self.bound.passes(measured, limit);
        record(self, measured, limit, passed);
        passed
    }
}

/// Asserts a validation check and logs it (see the crate docs).
///
/// ```text
/// check!(
///     id: "<crate>.<topic>.<quantity>",   // string literal, unique
///     what: "...",                        // string literal
///     reference: "...",                   // string literal
///     unit: "...",                        // string literal
///     measured: <f64 expression>,         // the error the test computes
///     at_most: <f64 limit>,               // or at_least:
///     "optional failure message {}", args...
/// );
/// ```
#[macro_export]
macro_rules! check {
    (
        id: $id:literal,
        what: $what:literal,
        reference: $reference:literal,
        unit: $unit:literal,
        measured: $measured:expr,
        $bound:ident: $limit:expr
        $(, $fmt:literal $(, $arg:expr)*)? $(,)?
    ) => {{
        let measured: f64 = $measured;
        let limit: f64 = $limit;
        let check = $crate::Check {
            id: $id,
            package: env!("CARGO_PKG_NAME"),
            file: file!(),
            line: line!(),
            what: $what,
            reference: $reference,
            unit: $unit,
            bound: $crate::__bound!($bound),
        };
        if !check.evaluate(measured, limit) {
            panic!(
                "validation check `{}` failed: {}: measured {:e} {}, required {} {:e}{}",
                check.id,
                check.what,
                measured,
                check.unit,
                check.bound.symbol(),
                limit,
                $crate::__extra!($($fmt $(, $arg)*)?)
            );
        }
    }};
}

/// The optional failure message of [`check!`], prefixed with `": "`
/// (internal).
#[doc(hidden)]
#[macro_export]
macro_rules! __extra {
    () => {
        String::new()
    };
    ($fmt:literal $(, $arg:expr)*) => {
        format!(": {}", format!($fmt $(, $arg)*))
    };
}

/// Maps the bound keyword of [`check!`] to a [`Bound`] (internal).
#[doc(hidden)]
#[macro_export]
macro_rules! __bound {
    (at_most) => {
        $crate::Bound::AtMost
    };
    (at_least) => {
        $crate::Bound::AtLeast
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    const C: Check = Check {
        id: "validation.self.test",
        package: "liftsim-validation",
        file: "src/lib.rs",
        line: 1,
        what: "w",
        reference: "r",
        unit: "m",
        bound: Bound::AtMost,
    };

    #[test]
    fn bounds() {
        assert!(Bound::AtMost.passes(1.0, 1.0));
        assert!(!Bound::AtMost.passes(1.1, 1.0));
        assert!(!Bound::AtMost.passes(f64::NAN, 1.0));
        assert!(Bound::AtLeast.passes(4.0, 3.8));
        assert!(!Bound::AtLeast.passes(3.7, 3.8));
        assert!(!Bound::AtLeast.passes(f64::NAN, 3.8));
    }

    #[test]
    fn line_is_one_json_object() {
        let l = json_line(&C, "my_test", 1.5e-7, 1e-6, true);
        assert!(l.ends_with('\n'));
        assert_eq!(l.matches('\n').count(), 1);
        assert!(l.starts_with("{\"id\":\"validation.self.test\""));
        assert!(l.contains("\"measured\":1.5e-7"));
        assert!(l.contains("\"limit\":1e-6"));
        assert!(l.contains("\"bound\":\"<=\""));
        assert!(l.contains("\"passed\":true"));
        let nan = json_line(&C, "t", f64::NAN, f64::INFINITY, false);
        assert!(nan.contains("\"measured\":null"));
        assert!(nan.contains("\"limit\":null"));
    }

    #[test]
    fn appends_whole_lines() {
        let dir = std::env::temp_dir().join(format!("liftsim-validation-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("log.jsonl");
        let _ = std::fs::remove_file(&path);
        std::thread::scope(|s| {
            for t in 0..8 {
                let path = &path;
                s.spawn(move || {
                    for i in 0..50 {
                        let l = json_line(&C, &format!("t{t}"), f64::from(i), 1.0, true);
                        append_line(path, &l).unwrap();
                    }
                });
            }
        });
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(text.lines().count(), 400);
        assert!(text.lines().all(|l| l.starts_with('{') && l.ends_with('}')));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn macro_passes_and_fails() {
        check!(
            id: "validation.self.pass",
            what: "w",
            reference: "r",
            unit: "-",
            measured: 0.5,
            at_most: 1.0,
        );
        let r = std::panic::catch_unwind(|| {
            check!(
                id: "validation.self.fail",
                what: "w",
                reference: "r",
                unit: "-",
                measured: 3.0,
                at_least: 3.8,
                "order {}", 3
            );
        });
        let msg = r.unwrap_err();
        let msg = msg.downcast_ref::<String>().unwrap();
        assert!(msg.contains("validation.self.fail"), "{msg}");
        assert!(msg.contains(">= 3.8e0: order 3"), "{msg}");
    }
}
