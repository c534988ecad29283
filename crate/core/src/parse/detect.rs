//! What a text is: refused when it is no CSV text (before it is tokenised), and which layout
//! its tokenised table has (the rules are the parse module's doc).

use super::positions;
use super::tokenize::Table;
use super::Layout;
use crate::error::{Error, Result};

/// Refuses empty text, binary bytes and UTF-16 (NUL characters), and JSON / XML / HTML; says
/// whether the text has a `"` anywhere (found in the same pass over the bytes) and how many
/// `\n` it has.
pub(super) fn check_is_text(text: &str) -> Result<(bool, usize)> {
    if text.trim().is_empty() {
        return Err(Error::layout("the file is empty"));
    }
    // U+FFFE is no character: it is a byte-order mark read in the wrong byte order, the start
    // of UTF-16 (or UTF-32) text decoded as if it were UTF-8 somewhere on the way.
    if text.starts_with('\u{fffe}') {
        return Err(Error::parse(
            1,
            None,
            "the file starts with U+FFFE, a byte-swapped byte-order mark: it is UTF-16 text, \
             not a UTF-8 CSV file (save it as CSV UTF-8)",
        ));
    }
    // Scan bytes, not chars: a control character is an ASCII byte below 0x20 or 0x7F, or
    // U+0080..U+009F, which UTF-8 writes as 0xC2 0x80..0x9F. Only a hit is decoded.
    let bytes = text.as_bytes();
    // Blocks of printable ASCII and line ends (nearly every block of a CSV file) are passed
    // over whole: the flag is a branch-free OR over the block, which the compiler vectorises.
    const BLOCK: usize = 64;
    // Whether a block is clean, and whether it has a quote.
    let scan = |block: &[u8]| {
        block.iter().fold((true, false), |(clean, quote), &b| {
            (
                clean & !((b < 0x20 && b != b'\n' && b != b'\r' && b != b'\t') || b >= 0x7f),
                quote | (b == b'"'),
            )
        })
    };
    let mut quoted = false;
    let mut block = 0;
    let mut hit = None;
    'blocks: while block < bytes.len() {
        let end = (block + BLOCK).min(bytes.len());
        let (clean, quote) = scan(&bytes[block..end]);
        quoted |= quote;
        if end - block < BLOCK || !clean {
            for i in block..end {
                let bad = match bytes[i] {
                    b'\n' | b'\t' | b'\r' => false,
                    b if b < 0x20 || b == 0x7f => true,
                    // U+0085 (next line) is allowed.
                    0xc2 => matches!(bytes.get(i + 1), Some(0x80..=0x84 | 0x86..=0x9f)),
                    _ => false,
                };
                if bad {
                    hit = Some(i);
                    break 'blocks;
                }
            }
        }
        block = end;
    }
    if let Some(i) = hit {
        let line = 1 + bytes[..i].iter().filter(|&&b| b == b'\n').count() as u64;
        let c = text.get(i..).and_then(|t| t.chars().next()).unwrap_or('\0');
        if c == '\0' {
            return Err(Error::parse(
                line,
                None,
                "the file contains NUL characters: it is binary or UTF-16 text, \
                 not a UTF-8 CSV file (save it as CSV UTF-8)",
            ));
        }
        return Err(Error::parse(
            line,
            None,
            format!(
                "the file contains the control character U+{:04X}: it looks binary, \
                 not a CSV text file",
                u32::from(c)
            ),
        ));
    }
    let first = text.trim_start().chars().next();
    if matches!(first, Some('{') | Some('[') | Some('<')) {
        return Err(Error::layout(
            "the file looks like JSON, XML or HTML, not a CSV table",
        ));
    }
    // A pass of its own, which the compiler vectorises (counted in the pass above, the
    // scan was not).
    let lines = bytes.iter().filter(|&&b| b == b'\n').count();
    Ok((quoted, lines))
}

/// Which layout a tokenised table is (see the parse module's doc).
pub(super) fn layout(table: &Table) -> Layout {
    let header = &table.header().fields;
    if header
        .get(0)
        .is_some_and(|s| s.eq_ignore_ascii_case("scorer"))
    {
        return Layout::DeepLabCut;
    }
    let has = |name: &str| header.iter().any(|h| h.eq_ignore_ascii_case(name));
    if has("track") && has("frame_idx") {
        return Layout::Sleap;
    }
    if table.comment_lines == 0 && positions::looks_like_positions(header) {
        Layout::Positions
    } else {
        Layout::Signals
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_byte_swapped_mark_is_named_as_utf16() {
        let e = check_is_text("\u{fffe}frame,a_x,a_y\n0,1,2\n")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("U+FFFE") && e.contains("UTF-16") && !e.contains("twice"),
            "{e}"
        );
    }

    #[test]
    fn quotes_and_line_feeds_are_counted_in_the_text_check() {
        let text = "a,\"b\"\n1,2\r\n\n\t3,4\u{e9}\n".repeat(9);
        for from in 0..20 {
            for to in (from..text.len()).step_by(7) {
                let Some(part) = text.get(from..to) else {
                    continue;
                };
                if part.trim().is_empty() {
                    continue;
                }
                let expected = (part.contains('"'), part.matches('\n').count());
                assert_eq!(check_is_text(part).unwrap(), expected, "{part:?}");
            }
        }
    }
}
