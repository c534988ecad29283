//! How the readers' messages name a cell: the 1-based column number and a shortened text.
//! A leaf of `parse`, so that the tokeniser, the number reader and the column helpers can all
//! use it without importing each other.

/// A 0-based column index as the 1-based column number of messages.
pub(crate) fn col_number(col: usize) -> u64 {
    u64::try_from(col).unwrap_or(u64::MAX).saturating_add(1)
}

/// Text cut to at most `max` characters (an ellipsis marks the cut), for messages.
pub(crate) fn shorten(text: &str, max: usize) -> String {
    if text.chars().count() <= max {
        text.to_owned()
    } else {
        let mut s: String = text.chars().take(max).collect();
        s.push('…');
        s
    }
}
