//! Terminal niceties: colour only when standard output is a terminal and
//! `NO_COLOR` is unset (<https://no-color.org>), and a progress bar on
//! standard error only when that is a terminal and the work takes more than
//! a moment.

use std::io::{IsTerminal, Write};
use std::time::{Duration, Instant};

/// Whether to colour what goes to standard output.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Style {
    /// Whether to wrap text in ANSI colour codes.
    pub colour: bool,
}

impl Style {
    /// No colour: for files, pipes and tests.
    pub const PLAIN: Style = Style { colour: false };

    /// Colour when stdout is a terminal and `NO_COLOR` is unset or empty.
    pub fn detect() -> Style {
        let no_color = std::env::var_os("NO_COLOR").is_some_and(|v| !v.is_empty());
        Style {
            colour: !no_color && std::io::stdout().is_terminal(),
        }
    }

    /// `s` in green, when colouring.
    pub fn green(self, s: &str) -> String {
        self.paint("32", s)
    }

    /// `s` in red, when colouring.
    pub fn red(self, s: &str) -> String {
        self.paint("31", s)
    }

    /// `s` in bold, when colouring.
    pub fn bold(self, s: &str) -> String {
        self.paint("1", s)
    }

    fn paint(self, code: &str, s: &str) -> String {
        if self.colour {
            format!("\x1b[{code}m{s}\x1b[0m")
        } else {
            s.to_string()
        }
    }
}

/// Characters of `s` as they take room on a terminal: ANSI colour codes
/// take none.
pub fn visible_len(s: &str) -> usize {
    let mut n = 0;
    let mut in_escape = false;
    for c in s.chars() {
        if in_escape {
            in_escape = c != 'm';
        } else if c == '\x1b' {
            in_escape = true;
        } else {
            n += 1;
        }
    }
    n
}

/// A one-line progress bar on stderr. It stays silent unless stderr is a
/// terminal and the work has already taken longer than [`Progress::DELAY`],
/// so quick runs and redirected runs print nothing.
pub struct Progress {
    total: usize,
    start: Instant,
    enabled: bool,
    shown: bool,
    last_draw: Option<Instant>,
}

impl Progress {
    /// How long the work must have taken before the bar is drawn.
    pub const DELAY: Duration = Duration::from_millis(400);

    /// A bar for `total` steps of work, timed from now.
    pub fn new(total: usize) -> Progress {
        Progress {
            total,
            start: Instant::now(),
            enabled: std::io::stderr().is_terminal(),
            shown: false,
            last_draw: None,
        }
    }

    /// Redraws the bar at `done` of the total steps, with `what` (the work
    /// under way) beside it; at most 20 times a second.
    pub fn update(&mut self, done: usize, what: &str) {
        if !self.enabled || self.start.elapsed() < Self::DELAY {
            return;
        }
        // At most 20 redraws a second: a terminal is slower than a search.
        if self
            .last_draw
            .is_some_and(|t| t.elapsed() < Duration::from_millis(50))
        {
            return;
        }
        self.last_draw = Some(Instant::now());
        self.shown = true;
        let line = bar(done, self.total, what, 28);
        let mut e = std::io::stderr().lock();
        let _ = write!(e, "\r\x1b[2K{line}");
        let _ = e.flush();
    }

    /// Clears the bar, if one was drawn.
    pub fn finish(&mut self) {
        if self.shown {
            let mut e = std::io::stderr().lock();
            let _ = write!(e, "\r\x1b[2K");
            let _ = e.flush();
            self.shown = false;
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.finish();
    }
}

/// `[#####.....] 12/75 greek salad / ids`, `width` cells wide.
pub fn bar(done: usize, total: usize, what: &str, width: usize) -> String {
    let filled = (done * width)
        .checked_div(total)
        .unwrap_or(width)
        .min(width);
    let what: String = crate::emit::readable::printable(what)
        .chars()
        .take(40)
        .collect();
    format!(
        "[{}{}] {done}/{total} {what}",
        "#".repeat(filled),
        ".".repeat(width - filled)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colour_codes_take_no_room_and_plain_adds_none() {
        let on = Style { colour: true };
        assert_eq!(visible_len(&on.red("no")), 2);
        assert_eq!(Style::PLAIN.red("no"), "no");
    }

    #[test]
    fn the_bar_fills_in_proportion() {
        assert_eq!(bar(0, 4, "a", 8), "[........] 0/4 a");
        assert_eq!(bar(2, 4, "a", 8), "[####....] 2/4 a");
        assert_eq!(bar(4, 4, "a", 8), "[########] 4/4 a");
        assert_eq!(bar(0, 0, "a", 4), "[####] 0/0 a");
    }
}
