//! The results-page check: a page of measured results gives the command
//! that regenerates them, so that a reader can rerun it rather than trust
//! a number of unknown origin.
//!
//! The results pages are [`is_results_page`]'s: `docs/results.md`,
//! everything under `docs/results/`, `docs/campaigns.md`,
//! `docs/operations.md` and `docs/performance.md`. A page passes when a
//! fenced code block holds a line that starts with `cargo ` or `liftsim `
//! (a leading `$ ` allowed), or an inline code span does.

use std::path::Path;

use super::Failure;

/// The results pages other than those under `docs/results/`.
const PAGES: [&str; 4] = [
    "docs/results.md",
    "docs/campaigns.md",
    "docs/operations.md",
    "docs/performance.md",
];

/// Whether the repository-relative `path` is a results page.
pub fn is_results_page(path: &Path) -> bool {
    let s = path.to_string_lossy().replace('\\', "/");
    s.ends_with(".md") && (s.starts_with("docs/results/") || PAGES.contains(&s.as_str()))
}

fn is_command(s: &str) -> bool {
    let s = s.trim();
    let s = s.strip_prefix("$ ").unwrap_or(s);
    s.starts_with("cargo ") || s.starts_with("liftsim ")
}

/// The failure of a results page that gives no command.
pub fn check(path: &Path, text: &str) -> Option<Failure> {
    let mut fenced = false;
    for line in text.lines() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
            continue;
        }
        let found = if fenced {
            is_command(line)
        } else {
            line.split('`').skip(1).step_by(2).any(is_command)
        };
        if found {
            return None;
        }
    }
    Some(Failure::new(
        path,
        1,
        "a results page without the command that regenerates it: add the `cargo ...` or \
         `liftsim ...` command",
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pages_are_known() {
        for p in [
            "docs/results.md",
            "docs/results/campaigns.md",
            "docs/performance.md",
        ] {
            assert!(is_results_page(Path::new(p)), "{p}");
        }
        for p in [
            "docs/theory.md",
            "docs/results/thesis/stats.csv",
            "README.md",
        ] {
            assert!(!is_results_page(Path::new(p)), "{p}");
        }
    }

    #[test]
    fn a_page_without_a_command_fails() {
        let p = Path::new("docs/results.md");
        assert!(check(p, "# Results\n\nSS5: 12 kN.\n").is_some());
        assert!(check(p, "Run `cargo` for it.\n").is_some());
        assert!(check(p, "```text\ncargo\n```\n").is_some());
        assert!(
            check(
                p,
                "Made by `cargo xtask sweep data/campaigns/thesis.toml`.\n"
            )
            .is_none()
        );
        assert!(check(p, "```sh\n$ liftsim run thesis-ss5\n```\n").is_none());
    }
}
