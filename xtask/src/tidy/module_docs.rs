//! The module-doc check: every Rust file starts with a `//!` module doc
//! that says what the module holds (after rust-analyzer's tidy).

use std::path::Path;

use super::Failure;

/// The failure of a Rust file whose first line is not a `//!` doc.
pub fn check(path: &Path, source: &str) -> Option<Failure> {
    let first = source.lines().next().unwrap_or_default();
    (!first.starts_with("//!")).then(|| {
        Failure::new(
            path,
            1,
            "does not start with a `//!` module doc saying what the module holds",
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_without_a_module_doc_fails() {
        let p = Path::new("crates/x/src/a.rs");
        assert!(check(p, "//! The a module.\nfn f() {}\n").is_none());
        for bad in [
            "fn f() {}\n",
            "\n//! late\n",
            "/// item doc\nfn f() {}\n",
            "",
        ] {
            let f = check(p, bad).expect(bad);
            assert_eq!(f.line, 1);
        }
    }
}
