//! A set of small dense indices (object or unit ids) as one bit each: a
//! search that marks what it has met pays one zeroed bit per id of the
//! graph up front instead of hashing and growing a table as it goes.

/// Which of the indices `0..n` are marked.
#[derive(Clone, Debug)]
pub struct Marks {
    words: Vec<u64>,
}

impl Marks {
    /// No index of `0..n` marked.
    pub fn new(n: usize) -> Self {
        Marks {
            words: vec![0; n.div_ceil(64)],
        }
    }

    /// Marks `i`; true when it was not marked before (as
    /// `HashSet::insert`).
    pub fn insert(&mut self, i: usize) -> bool {
        let (w, bit) = (i / 64, 1u64 << (i % 64));
        let was = self.words[w] & bit != 0;
        self.words[w] |= bit;
        !was
    }

    /// Whether `i` is marked.
    pub fn contains(&self, i: usize) -> bool {
        self.words[i / 64] & (1u64 << (i % 64)) != 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn marks_are_set_once_and_kept() {
        let mut m = Marks::new(130);
        for i in [0, 63, 64, 129] {
            assert!(!m.contains(i));
            assert!(m.insert(i));
            assert!(!m.insert(i));
            assert!(m.contains(i));
        }
        let set: Vec<usize> = (0..130).filter(|&i| m.contains(i)).collect();
        assert_eq!(set, [0, 63, 64, 129]);
    }
}
