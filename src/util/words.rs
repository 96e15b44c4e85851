//! Words for people, for every layer that writes a message: a count with
//! its noun in the singular or the plural (`1 unit`, `2 units`, never
//! `unit(s)`), and lists bounded in length (`a, b, c … and 5088 more`), so
//! that no message grows with the size of the FOON. The printers use them
//! through [`crate::emit::readable`], which adds numbers and escapes.

/// Between objects in a one-line list: an object's own description holds
/// `;` and `,` (`bottle (opened; contains {water})`), so neither can tell
/// where one object ends.
pub const OBJECT_SEP: &str = " | ";

/// How many items a list shows before `… and N more`, unless a caller says
/// otherwise.
pub const LIST_MAX: usize = 10;

/// `n` and its noun: `1 unit`, `2 units`. The plural is the noun with `s`
/// added.
pub fn count(n: usize, noun: &str) -> String {
    if n == 1 {
        format!("1 {noun}")
    } else {
        format!("{n} {noun}s")
    }
}

/// The noun alone, in the singular for 1 and in the plural (`s` added)
/// otherwise: for sentences that give the number elsewhere.
pub fn noun(n: usize, noun: &str) -> String {
    if n == 1 {
        noun.to_string()
    } else {
        format!("{noun}s")
    }
}

/// At most `max` of `items` joined by `sep`; when there are more, the last
/// shown is followed by `sep`, `… and N more`. `items` is read only as far
/// as needed, besides its length.
pub fn bounded<I, S>(items: I, max: usize, sep: &str) -> String
where
    I: IntoIterator<Item = S>,
    I::IntoIter: ExactSizeIterator,
    S: AsRef<str>,
{
    let items = items.into_iter();
    let total = items.len();
    let mut out = String::new();
    for (i, item) in items.take(max).enumerate() {
        if i > 0 {
            out.push_str(sep);
        }
        out.push_str(item.as_ref());
    }
    if total > max {
        if max > 0 {
            out.push_str(sep);
        }
        out.push_str(&more(total - max));
    }
    out
}

/// `… and N more`.
pub fn more(n: usize) -> String {
    format!("… and {n} more")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plurals_and_bounds() {
        assert_eq!(count(1, "unit"), "1 unit");
        assert_eq!(count(0, "unit"), "0 units");
        assert_eq!(bounded(["a", "b"], 2, ", "), "a, b");
        assert_eq!(bounded(["a", "b", "c"], 2, "; "), "a; b; … and 1 more");
        assert_eq!(bounded(Vec::<String>::new(), 2, ", "), "");
        assert_eq!(bounded(["a"], 0, ", "), "… and 1 more");
    }
}
