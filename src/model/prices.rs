//! What it costs to put an object in the kitchen, for the shopping list:
//! a price (or an effort) per object, in thousandths, so that totals are
//! whole numbers and the cheapest list is exact. `format::prices` reads
//! them from their file.

use crate::model::object::{ObjId, ObjectSpec};
use crate::model::problem::Problem;
use rustc_hash::FxHashMap;

/// Prices are kept in thousandths: a price has at most three decimals.
pub const SCALE: u64 = 1000;

/// The largest price, in whole units: totals of thousandths stay exact in
/// a float far beyond any shopping list.
pub const MAX_PRICE: u64 = 1_000_000;

/// A price per object: by the object in full, else by its label, else the
/// default (1 unless the file says otherwise).
#[derive(Clone, Debug)]
pub struct Prices {
    /// Price in thousandths of objects given in full.
    pub objects: Vec<(ObjectSpec, u64)>,
    /// Price in thousandths of every object of a label (normalised).
    pub labels: FxHashMap<String, u64>,
    /// Price in thousandths of every other object.
    pub default: u64,
}

impl Default for Prices {
    /// Every object costs 1: the fewest objects.
    fn default() -> Prices {
        Prices {
            objects: Vec::new(),
            labels: FxHashMap::default(),
            default: SCALE,
        }
    }
}

impl Prices {
    /// Whether every object costs the same: the cheapest list is then the
    /// shortest.
    pub fn is_uniform(&self) -> bool {
        self.objects.is_empty() && self.labels.is_empty()
    }

    /// The prices of `p`'s objects, looked up once: a function from object
    /// to thousandths.
    pub fn resolve<'a>(&'a self, p: &'a Problem) -> impl Fn(ObjId) -> u64 + 'a {
        let by_id: FxHashMap<ObjId, u64> = self
            .objects
            .iter()
            .filter_map(|(spec, price)| p.foon.find_spec(spec).map(|o| (o, *price)))
            .collect();
        move |o: ObjId| {
            if let Some(&price) = by_id.get(&o) {
                return price;
            }
            let label = p.foon.names.resolve(p.foon.object(o).label());
            self.labels.get(label).copied().unwrap_or(self.default)
        }
    }
}

/// Thousandths as a decimal number for people: `2.5`, `1`, `0.125`.
pub fn show(milli: u64) -> String {
    let whole = milli / SCALE;
    let frac = milli % SCALE;
    if frac == 0 {
        return whole.to_string();
    }
    let s = format!("{whole}.{frac:03}");
    s.trim_end_matches('0').to_string()
}

#[cfg(test)]
mod tests {
    #[test]
    fn thousandths_read_as_decimals() {
        assert_eq!(super::show(2500), "2.5");
        assert_eq!(super::show(1000), "1");
        assert_eq!(super::show(125), "0.125");
        assert_eq!(super::show(0), "0");
    }
}
