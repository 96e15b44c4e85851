//! A prices (or effort) file for the shopping list: `WHAT<TAB>price` per
//! line, `#` comments and blank lines allowed. `WHAT` is an object in full
//! as a JSON object of `kitchen.json` (`{"label": "bottle", "ingredients":
//! ["water"]}`), a label (every object of that label), or `*` (every other
//! object; 1 unless given). A price is a number from 0 to
//! [`MAX_PRICE`] with at most three decimals (`2`, `0.5`, `1.125`): prices
//! are kept in thousandths, so the cheapest list is exact. An object given
//! in full beats its label's line; a second line for the same thing is an
//! error naming both lines (it was taken silently, the later one winning).

use crate::error::{Error, Result};
use crate::model::object::ObjectSpec;
use crate::util::intern::normalize;

pub use crate::model::prices::{MAX_PRICE, Prices, SCALE};

/// Parses a prices file's text; `name` is used in errors.
pub fn read_prices_str(text: &str, name: &str) -> Result<Prices> {
    let mut prices = Prices::default();
    // The line of each thing priced, to name the first of two.
    let mut default_line: Option<usize> = None;
    let mut label_lines: rustc_hash::FxHashMap<String, usize> = Default::default();
    let mut object_lines: Vec<usize> = Vec::new();
    let twice = |no: usize, what: &str, first: usize| {
        Error::parse(
            name,
            no,
            format!("{what} has a price already, on line {first}: expected one line for each"),
        )
    };
    for (i, raw) in text.lines().enumerate() {
        let no = i + 1;
        let line = raw.strip_suffix('\r').unwrap_or(raw);
        if line.trim().is_empty() || line.starts_with('#') {
            continue;
        }
        let Some((what, price)) = line.rsplit_once('\t') else {
            return Err(Error::parse(name, no, "expected WHAT<TAB>price"));
        };
        let price = milli(price.trim()).map_err(|m| Error::parse(name, no, m))?;
        let what = what.trim();
        if what == "*" {
            if let Some(first) = default_line.replace(no) {
                return Err(twice(no, "`*`", first));
            }
            prices.default = price;
        } else if what.starts_with('{') {
            let spec: ObjectSpec = serde_json::from_str(what).map_err(|e| {
                let at = format!(" at line {} column {}", e.line(), e.column());
                Error::parse(
                    name,
                    no,
                    format!(
                        "{}; expected an object {{\"label\", \"states\", \"ingredients\", \"container\"}}",
                        // serde's message quotes the field as written: cut
                        // past its usual length (the field list included).
                        crate::error::excerpt_to(&e.to_string().replace(&at, ""), 120)
                    ),
                )
            })?;
            if let Some(k) = prices.objects.iter().position(|(s, _)| s == &spec) {
                return Err(twice(no, "this object", object_lines[k]));
            }
            prices.objects.push((spec, price));
            object_lines.push(no);
        } else {
            let label = normalize(what);
            if label.is_empty() {
                return Err(Error::parse(
                    name,
                    no,
                    "expected a label, an object or * before the tab",
                ));
            }
            if let Some(&first) = label_lines.get(label.as_ref()) {
                return Err(twice(
                    no,
                    &format!("`{}`", crate::error::excerpt(&label)),
                    first,
                ));
            }
            label_lines.insert(label.to_string(), no);
            prices.labels.insert(label.into_owned(), price);
        }
    }
    Ok(prices)
}

/// `2`, `0.5`, `1.125` in thousandths.
fn milli(s: &str) -> std::result::Result<u64, String> {
    let bad = || {
        format!(
            "price `{}` is not a number from 0 to {MAX_PRICE} with at most three decimals",
            crate::error::excerpt(s)
        )
    };
    let (whole, frac) = s.split_once('.').unwrap_or((s, ""));
    let digits = |d: &str| d.bytes().all(|b| b.is_ascii_digit());
    if whole.is_empty() && frac.is_empty() || !digits(whole) || !digits(frac) || frac.len() > 3 {
        return Err(bad());
    }
    let whole: u64 = if whole.is_empty() {
        0
    } else {
        whole.parse().map_err(|_| bad())?
    };
    if whole > MAX_PRICE {
        return Err(bad());
    }
    let frac: u64 = format!("{frac:0<3}").parse().map_err(|_| bad())?;
    let m = whole * SCALE + frac;
    if m > MAX_PRICE * SCALE {
        return Err(bad());
    }
    Ok(m)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_objects_labels_and_a_default() {
        let p = read_prices_str(
            "# prices\n*\t2\nbottle\t0.5\n{\"label\": \"Bottle\", \"ingredients\": [\"water\"]}\t1.125\n",
            "prices.txt",
        )
        .unwrap();
        assert_eq!(p.default, 2000);
        assert_eq!(p.labels["bottle"], 500);
        assert_eq!(p.objects[0].1, 1125);
        assert!(!p.is_uniform());
    }

    #[test]
    fn bad_prices_are_located() {
        for (text, msg) in [
            ("bottle 2\n", "prices.txt:1: expected WHAT<TAB>price"),
            (
                "a\t1\nbottle\t-1\n",
                "prices.txt:2: price `-1` is not a number",
            ),
            ("bottle\t0.0001\n", "prices.txt:1: price `0.0001`"),
            ("bottle\t1e3\n", "prices.txt:1: price `1e3`"),
            ("bottle\t2000000\n", "prices.txt:1: price `2000000`"),
            ("\t1\n", "prices.txt:1: expected a label"),
            (
                "ice\t1\n*\t2\nIce\t3\n",
                "prices.txt:3: `ice` has a price already, on line 1",
            ),
            (
                "*\t1\n*\t0\n",
                "prices.txt:2: `*` has a price already, on line 1",
            ),
            (
                "{\"label\": \"a\"}\t1\n{\"label\": \"a\"}\t2\n",
                "prices.txt:2: this object has a price already, on line 1",
            ),
            (
                "{\"x\": 1}\t1\n",
                "prices.txt:1: unknown field `x`, expected one of `label`",
            ),
        ] {
            let e = read_prices_str(text, "prices.txt").unwrap_err().to_string();
            assert!(e.starts_with(msg), "{text:?}: {e}");
        }
        assert_eq!(milli(".5"), Ok(500));
        assert_eq!(milli("3."), Ok(3000));
        assert!(milli(".").is_err());
    }
}
