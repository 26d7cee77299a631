//! The comments of a Rust source file, line by line: what tidy's history
//! check reads in a `.rs` file (doc comments, line comments and block
//! comments, but not string literals or code).
//!
//! A small lexer, not a parser: it tracks string literals (with escapes),
//! raw strings (`r#"..."#`), byte and C strings, char literals (told from
//! lifetimes by the closing quote) and nested block comments, which is
//! enough to never mistake a `//` inside a string for a comment.

/// One line's comment text (1-based line number, the text after the
/// comment opener; a block comment spanning lines gives one entry per
/// line).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CommentLine {
    /// 1-based line number.
    pub line: usize,
    /// The comment's text on that line.
    pub text: String,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum State {
    Code,
    Str,
    RawStr(usize),
    Block(usize),
}

/// The comments of `source`, in order.
pub fn comments(source: &str) -> Vec<CommentLine> {
    let mut out = Vec::new();
    let mut state = State::Code;
    for (i, line) in source.lines().enumerate() {
        let chars: Vec<char> = line.chars().collect();
        let mut text = String::new();
        let mut j = 0;
        while j < chars.len() {
            let c = chars[j];
            let next = chars.get(j + 1).copied();
            match state {
                State::Code => match (c, next) {
                    ('/', Some('/')) => {
                        text.extend(&chars[j + 2..]);
                        j = chars.len();
                        continue;
                    }
                    ('/', Some('*')) => {
                        state = State::Block(1);
                        j += 2;
                        continue;
                    }
                    ('"', _) => state = State::Str,
                    ('r', Some('"' | '#')) if !ident_before(&chars, j) => {
                        let hashes = chars[j + 1..].iter().take_while(|&&h| h == '#').count();
                        if chars.get(j + 1 + hashes) == Some(&'"') {
                            state = State::RawStr(hashes);
                            j += hashes + 2;
                            continue;
                        }
                    }
                    ('\'', _) => j += char_literal_len(&chars[j..]).saturating_sub(1),
                    _ => {}
                },
                State::Str => match c {
                    '\\' => j += 1,
                    '"' => state = State::Code,
                    _ => {}
                },
                State::RawStr(hashes) => {
                    if c == '"'
                        && chars[j + 1..]
                            .iter()
                            .take(hashes)
                            .filter(|&&h| h == '#')
                            .count()
                            == hashes
                    {
                        state = State::Code;
                        j += hashes;
                    }
                }
                State::Block(depth) => match (c, next) {
                    ('*', Some('/')) => {
                        state = if depth == 1 {
                            State::Code
                        } else {
                            State::Block(depth - 1)
                        };
                        j += 2;
                        continue;
                    }
                    ('/', Some('*')) => {
                        state = State::Block(depth + 1);
                        j += 2;
                        continue;
                    }
                    _ => text.push(c),
                },
            }
            j += 1;
        }
        if !text.trim().is_empty() {
            out.push(CommentLine { line: i + 1, text });
        }
    }
    out
}

/// Whether the `r` at `j` ends an identifier (`for`, `bar`) rather than
/// opening a raw string (`r"`, `br"`, `cr"`).
fn ident_before(chars: &[char], j: usize) -> bool {
    let is_ident = |c: char| c.is_alphanumeric() || c == '_';
    match j {
        0 => false,
        _ if matches!(chars[j - 1], 'b' | 'c') => j >= 2 && is_ident(chars[j - 2]),
        _ => is_ident(chars[j - 1]),
    }
}

/// The length of a char literal starting at `s[0] == '\''`, or 1 for a
/// lifetime or label (`'a`).
fn char_literal_len(s: &[char]) -> usize {
    match s.get(1) {
        Some('\\') => s[2..].iter().position(|&c| c == '\'').map_or(1, |p| p + 3),
        Some(_) if s.get(2) == Some(&'\'') => 3,
        _ => 1,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn texts(src: &str) -> Vec<(usize, String)> {
        comments(src)
            .into_iter()
            .map(|c| (c.line, c.text.trim().to_owned()))
            .collect()
    }

    #[test]
    fn finds_line_doc_and_block_comments() {
        let src = "//! module\nfn f() {} // trailing\n/// doc\n/* a\n b */ x\n";
        assert_eq!(
            texts(src),
            [
                (1, "! module".into()),
                (2, "trailing".into()),
                (3, "/ doc".into()),
                (4, "a".into()),
                (5, "b".into())
            ]
        );
    }

    #[test]
    fn strings_and_chars_are_not_comments() {
        let src = "let a = \"// not\"; let b = r#\"/* no \"# ; let c = '\"'; // yes\n\
                   let d = '\\''; fn g<'a>(x: &'a str) {} // also\n\
                   let e = \"esc \\\" // still string\";\n";
        assert_eq!(texts(src), [(1, "yes".into()), (2, "also".into())]);
    }

    #[test]
    fn a_raw_string_spans_lines() {
        let src = "let s = r\"\n// inside\n\";\n// outside\n";
        assert_eq!(texts(src), [(4, "outside".into())]);
    }

    #[test]
    fn block_comments_nest() {
        let src = "/* a /* b */ still */ code // c\n";
        let t = texts(src);
        assert_eq!(t.len(), 1);
        assert!(t[0].1.contains("still") && t[0].1.ends_with('c'), "{t:?}");
        assert!(!t[0].1.contains("code"), "{t:?}");
    }
}
