//! Sorting the short lists of an object or a unit (a few states, a few
//! inputs): by insertion, which for a handful of items is a few
//! comparisons, where the general sort first spends more on choosing how to
//! sort. Long lists go to the general sort.

/// Sorts `v`, by insertion when it is short.
pub fn sort_small<T: Ord + Copy>(v: &mut [T]) {
    if v.len() > 16 {
        v.sort_unstable();
        return;
    }
    for i in 1..v.len() {
        let x = v[i];
        let mut j = i;
        while j > 0 && v[j - 1] > x {
            v[j] = v[j - 1];
            j -= 1;
        }
        v[j] = x;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_and_long_lists_come_out_sorted() {
        let mut seed = 7u32;
        for len in 0..40 {
            let mut v: Vec<u32> = (0..len)
                .map(|_| {
                    seed = seed.wrapping_mul(1_103_515_245).wrapping_add(12_345);
                    seed >> 28
                })
                .collect();
            let mut want = v.clone();
            want.sort();
            sort_small(&mut v);
            assert_eq!(v, want);
        }
    }
}
