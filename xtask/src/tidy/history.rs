//! The history check: the docs and comments describe the code as it is.
//! History belongs in git, the project's process in its issue tracker.
//!
//! A line fails when it
//! * refers to an issue by number (the word, singular or plural, then a
//!   number with or without `#`): the tracker is not part of the
//!   repository;
//! * names a commit: a word of 7 to 40 lowercase hex digits that mixes
//!   digits and letters (so plain numbers, words and the mantissas of
//!   numbers like `6.169158e8` pass);
//! * cites the project's notes on the thesis, a file outside the
//!   repository (the thesis's errata are `docs/theory.md`'s "Corrections
//!   to the thesis");
//! * holds one of [`PHRASES`] (whole words, any case; a trailing plural
//!   `s` matches too).
//!
//! In `.rs` files only comments are read (doc, line and block comments;
//! see [`super::rust_comments`]); in Markdown and TOML files every line.
//! A line that must quote history carries the marker [`ALLOW_MARKER`]
//! (in Markdown inside an HTML comment); use it rarely. Words about the
//! thesis itself ("the thesis printed 0.5") are not history and pass.

use std::path::Path;

use super::Failure;
use super::rust_comments::comments;

/// The opt-out marker: a line holding it is not checked.
pub const ALLOW_MARKER: &str = "tidy:allow-history";

/// Phrases that narrate the project's history or process, one per entry,
/// matched as whole words in any case.
pub const PHRASES: &[&str] = &[
    // Compares the code with an earlier version of itself.
    "as before",
    // Describes a replaced scheme instead of the current one.
    "the scheme before",
    // Keeps dead alternatives in the text for a comparison of versions.
    "kept for comparison",
    // Tells what the code did in the past.
    "previously",
    // Tells what a value or a rule was in the past.
    "used to be",
    // Narrates an edit instead of stating the result.
    "was changed",
    // Defines the present by the past.
    "no longer",
    // Research narrative (how often a source was searched for); a table
    // lookup in code is spelt without the hyphen.
    "look-up",
    // Calls a value the default by contrast with an earlier one.
    "now the default",
    // Narrates a replacement instead of naming what is there.
    "was replaced",
    // Keeps superseded figures in the text; git keeps them.
    "kept for the record",
    // The project's working sessions are its process, not the code.
    "this session",
];

/// What is wrong with one line of text, if anything.
pub fn line_problem(text: &str) -> Option<String> {
    if text.contains(ALLOW_MARKER) {
        return None;
    }
    let lower = text.to_lowercase();
    if let Some(r) = issue_reference(&lower) {
        return Some(format!(
            "refers to `{r}`: the issue tracker is not in the repository; say what the code does"
        ));
    }
    if let Some(h) = commit_hash(&lower) {
        return Some(format!(
            "names commit `{h}`: history belongs in git; give the command that regenerates the result"
        ));
    }
    if lower.contains("thesis-notes") {
        return Some(
            "cites thesis-notes, a file outside the repository: cite docs/theory.md \
             (\"Corrections to the thesis\")"
                .to_owned(),
        );
    }
    PHRASES
        .iter()
        .find(|p| find_words(&lower, p).is_some())
        .map(|p| format!("narrates history (\"{p}\"): describe the code as it is"))
}

/// The failures of a Rust source file: its comments only.
pub fn check_rust(path: &Path, source: &str) -> Vec<Failure> {
    comments(source)
        .into_iter()
        .filter_map(|c| line_problem(&c.text).map(|what| Failure::new(path, c.line, what)))
        .collect()
}

/// The failures of a Markdown or TOML file: every line.
pub fn check_text(path: &Path, text: &str) -> Vec<Failure> {
    text.lines()
        .enumerate()
        .filter_map(|(i, l)| line_problem(l).map(|what| Failure::new(path, i + 1, what)))
        .collect()
}

fn is_word(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// The byte offset of `phrase` in `text` as whole words (a plural `s`
/// may follow).
fn find_words(text: &str, phrase: &str) -> Option<usize> {
    let mut from = 0;
    while let Some(p) = text[from..].find(phrase) {
        let start = from + p;
        let end = start + phrase.len();
        let before_ok = !text[..start].chars().next_back().is_some_and(is_word);
        let rest = &text[end..];
        let rest = rest.strip_prefix('s').unwrap_or(rest);
        let after_ok = !rest.chars().next().is_some_and(is_word);
        if before_ok && after_ok {
            return Some(start);
        }
        from = start + 1;
    }
    None
}

/// A reference to an issue by number in a lowercased line.
fn issue_reference(lower: &str) -> Option<String> {
    let mut from = 0;
    while let Some(p) = lower[from..].find("issue") {
        let start = from + p;
        from = start + 1;
        if lower[..start].chars().next_back().is_some_and(is_word) {
            continue;
        }
        let rest = &lower[start + "issue".len()..];
        let rest = rest.strip_prefix('s').unwrap_or(rest);
        let trimmed = rest.trim_start();
        if trimmed.len() == rest.len() {
            continue;
        }
        let digits = trimmed.strip_prefix('#').unwrap_or(trimmed);
        let n: String = digits.chars().take_while(char::is_ascii_digit).collect();
        if !n.is_empty() {
            return Some(format!("issue {n}"));
        }
    }
    None
}

/// A word of 7-40 lowercase hex digits with both digits and letters that
/// is not a number's exponent form (`169158e8`, `23456789e`).
fn commit_hash(lower: &str) -> Option<String> {
    let exponent_form = |w: &str| {
        w.split_once('e')
            .is_some_and(|(m, e)| m.chars().chain(e.chars()).all(|c| c.is_ascii_digit()))
    };
    lower
        .split(|c: char| !is_word(c))
        .find(|w| {
            (7..=40).contains(&w.len())
                && !exponent_form(w)
                && w.chars().all(|c| c.is_ascii_hexdigit())
                && w.chars().any(|c| c.is_ascii_digit())
                && w.chars().any(|c| c.is_ascii_alphabetic())
        })
        .map(str::to_owned)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fails(line: &str) -> bool {
        line_problem(line).is_some()
    }

    #[test]
    fn issue_references_fail() {
        for l in [
            "see issue 5",
            "Issue #12's figure",
            "(issues 5 and 6)",
            "ISSUE 7",
        ] {
            assert!(fails(l), "{l}");
        }
        for l in ["an issue with the drum", "reissue 5", "issue: slack"] {
            assert!(!fails(l), "{l}");
        }
    }

    #[test]
    fn commit_hashes_fail_and_numbers_pass() {
        for l in ["from commit e8c36ca", "engine `4e6addd`", "at b58a511."] {
            assert!(fails(l), "{l}");
        }
        for l in [
            "1000000 steps",
            "a deadbeef word",
            "0x9e3779b97f4a7c15",
            "= 6.169158e8 N",
            "1.23456789E+01",
            "seed/000_d9451797579fffc9.txt",
            "dt 1e-3 s",
        ] {
            assert!(!fails(l), "{l}");
        }
    }

    #[test]
    fn thesis_notes_fail() {
        assert!(fails("see thesis-notes item 5"));
        assert!(!fails("the thesis printed 0.5 for the added mass"));
    }

    #[test]
    fn each_phrase_fails_as_whole_words() {
        for p in PHRASES {
            assert!(fails(&format!("This {p} here.")), "{p}");
            let upper = p.to_uppercase();
            assert!(fails(&format!("x {upper}s y")), "{upper}s");
        }
        for l in [
            "a table lookup",
            "not as beforehand",
            "the scheme beforehand",
        ] {
            assert!(!fails(l), "{l}");
        }
    }

    #[test]
    fn the_marker_allows_a_line() {
        assert!(!fails("issue 5, quoted <!-- tidy:allow-history -->"));
    }

    #[test]
    fn rust_files_are_checked_in_comments_only() {
        let src = "//! Module.\nconst S: &str = \"issue 5\";\n// no longer used\nfn f() {} /* at e8c36ca */\n";
        let f = check_rust(Path::new("a.rs"), src);
        let lines: Vec<usize> = f.iter().map(|f| f.line).collect();
        assert_eq!(lines, [3, 4], "{f:?}");
    }

    #[test]
    fn text_files_are_checked_line_by_line() {
        let f = check_text(
            Path::new("d.md"),
            "# T\n\nIssue 5 figure\nfine\nas before\n",
        );
        let lines: Vec<usize> = f.iter().map(|f| f.line).collect();
        assert_eq!(lines, [3, 5]);
    }
}
