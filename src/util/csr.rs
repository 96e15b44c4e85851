//! Compressed sparse rows: a list of lists in two flat arrays, the layout the
//! searches walk (producers of an object, required inputs of a unit).

#[derive(Clone, Debug, Default)]
pub struct Csr<T> {
    offsets: Vec<u32>,
    items: Vec<T>,
}

impl<T: Copy> Csr<T> {
    /// Builds rows from `(row, item)` pairs; within a row, items keep the
    /// order in which the pairs came (so "file order" survives).
    pub fn from_pairs(rows: usize, pairs: &[(u32, T)]) -> Self {
        let mut offsets = vec![0u32; rows + 1];
        for &(r, _) in pairs {
            offsets[r as usize + 1] += 1;
        }
        for i in 0..rows {
            offsets[i + 1] += offsets[i];
        }
        let mut fill: Vec<u32> = offsets[..rows].to_vec();
        // Every slot is written below (one per pair); the first pair's item
        // is only a placeholder until then.
        let Some(&(_, placeholder)) = pairs.first() else {
            return Csr {
                offsets,
                items: Vec::new(),
            };
        };
        let mut items: Vec<T> = vec![placeholder; pairs.len()];
        for &(r, t) in pairs {
            items[fill[r as usize] as usize] = t;
            fill[r as usize] += 1;
        }
        Csr { offsets, items }
    }

    /// Builds rows one after another.
    pub fn from_rows<I: IntoIterator<Item = T>>(rows: impl IntoIterator<Item = I>) -> Self {
        let mut offsets = vec![0u32];
        let mut items = Vec::new();
        for row in rows {
            items.extend(row);
            offsets.push(items.len() as u32);
        }
        Csr { offsets, items }
    }

    /// Starts an empty table, to be filled with [`Csr::push`] and
    /// [`Csr::end_row`] (no allocation per row).
    pub fn new() -> Self {
        Csr {
            offsets: vec![0],
            items: Vec::new(),
        }
    }

    /// Adds an item to the row being built.
    pub fn push(&mut self, item: T) {
        self.items.push(item);
    }

    /// Closes the row being built.
    pub fn end_row(&mut self) {
        self.offsets.push(self.items.len() as u32);
    }

    /// Rows given as `offsets` (one more than the rows, starting at 0) into
    /// `items`.
    pub fn from_parts(offsets: Vec<u32>, items: Vec<T>) -> Self {
        debug_assert_eq!(offsets.first(), Some(&0));
        debug_assert_eq!(offsets.last().map(|&o| o as usize), Some(items.len()));
        Csr { offsets, items }
    }

    pub fn row(&self, i: usize) -> &[T] {
        &self.items[self.offsets[i] as usize..self.offsets[i + 1] as usize]
    }

    pub fn rows(&self) -> usize {
        self.offsets.len() - 1
    }

    /// Items over all rows.
    pub fn len(&self) -> usize {
        self.items.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pairs_keep_their_order_within_a_row() {
        let c = Csr::from_pairs(3, &[(2, 'a'), (0, 'b'), (2, 'c')]);
        assert_eq!(c.row(0), &['b']);
        assert_eq!(c.row(1), &[] as &[char]);
        assert_eq!(c.row(2), &['a', 'c']);
        let r = Csr::from_rows(vec![vec![1, 2], vec![], vec![3]]);
        assert_eq!(
            (r.row(0), r.row(1), r.row(2), r.rows()),
            (&[1, 2][..], &[][..], &[3][..], 3)
        );
        let mut b = Csr::new();
        b.push(1);
        b.push(2);
        b.end_row();
        b.end_row();
        b.push(3);
        b.end_row();
        assert_eq!(
            (b.row(0), b.row(1), b.row(2)),
            (r.row(0), r.row(1), r.row(2))
        );
    }
}
