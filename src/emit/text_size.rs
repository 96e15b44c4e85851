//! How much room a line of text takes, estimated from its characters (no
//! font files are read), and word wrapping to a width.
//!
//! The widths are per character class, in ems, a little above those of the
//! common sans-serif fonts (DejaVu Sans, the widest of them, included), so an
//! estimate errs on the side of room to spare.

/// Estimated width of `text` at `size` pixels.
pub fn width(text: &str, size: f64) -> f64 {
    text.chars().map(char_em).sum::<f64>() * size
}

fn char_em(c: char) -> f64 {
    match c {
        'i' | 'j' | 'l' | '\'' | '|' | '.' | ',' | ':' | ';' | '!' => 0.32,
        'f' | 't' | 'r' | ' ' | '(' | ')' | '[' | ']' | '{' | '}' | '-' => 0.42,
        'm' | 'w' => 0.92,
        'M' | 'W' => 1.0,
        'A'..='Z' => 0.74,
        '0'..='9' => 0.64,
        _ if c.is_ascii() => 0.62,
        // Anything else (accents, CJK): assume wide.
        _ => 1.0,
    }
}

/// Splits `text` into lines no wider than `max` pixels at `size`, breaking
/// at spaces; a single word wider than `max` gets a line of its own.
pub fn wrap(text: &str, size: f64, max: f64) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in text.split(' ').filter(|w| !w.is_empty()) {
        if line.is_empty() {
            line.push_str(word);
        } else if width(&line, size) + width(" ", size) + width(word, size) <= max {
            line.push(' ');
            line.push_str(word);
        } else {
            lines.push(std::mem::take(&mut line));
            line.push_str(word);
        }
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

#[cfg(test)]
mod tests {
    #[test]
    fn wrapping_respects_the_width_except_for_one_long_word() {
        let text = "tomato, onion, cucumber, sweet pepper, green pepper, oregano";
        let lines = super::wrap(text, 10.0, 100.0);
        assert!(lines.len() > 1);
        assert_eq!(lines.join(" "), text);
        for l in &lines {
            assert!(super::width(l, 10.0) <= 100.0, "{l}");
        }
        assert_eq!(super::wrap("pneumonoultramicroscopic", 10.0, 20.0).len(), 1);
    }

    #[test]
    fn wide_letters_take_more_room() {
        assert!(super::width("mmmm", 10.0) > super::width("iiii", 10.0) * 2.0);
    }
}
