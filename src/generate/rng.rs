//! SplitMix64 (Steele, Lea and Flood, 2014): a tiny generator whose output
//! depends only on the seed and integer arithmetic, so the same seed gives
//! the same FOON on every platform and with every version of every crate.

#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in `0..n` (Lemire's multiply-shift; the bias is below 2^-32
    /// for the sizes used here, which a synthetic FOON does not notice).
    pub fn below(&mut self, n: usize) -> usize {
        debug_assert!(n > 0);
        (((self.next_u64() >> 32) * n as u64) >> 32) as usize
    }

    /// True with probability `p`.
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit_f64() < p
    }

    /// Uniform in [0, 1), from the top 53 bits.
    pub fn unit_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// An index in `0..n` skewed towards 0 (a few ingredients are in most
    /// recipes, most in few): the square of a uniform draw.
    pub fn skewed(&mut self, n: usize) -> usize {
        let u = self.unit_f64();
        ((u * u * n as f64) as usize).min(n - 1)
    }

    /// Picks by weight: index `i` with probability `w[i] / sum(w)`.
    pub fn weighted(&mut self, w: &[u32]) -> usize {
        let total: u32 = w.iter().sum();
        let mut x = self.below(total as usize) as u32;
        for (i, &wi) in w.iter().enumerate() {
            if x < wi {
                return i;
            }
            x -= wi;
        }
        w.len() - 1
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_sequence_is_fixed_by_the_seed() {
        // First outputs of SplitMix64 from seed 0, as published with the
        // reference implementation (prng.di.unimi.it/splitmix64.c).
        let mut r = super::Rng::new(0);
        assert_eq!(r.next_u64(), 0xe220_a839_7b1d_cdaf);
        assert_eq!(r.next_u64(), 0x6e78_9e6a_a1b9_65f4);
        let mut a = super::Rng::new(7);
        let mut b = super::Rng::new(7);
        for _ in 0..100 {
            assert_eq!(a.below(1000), b.below(1000));
        }
    }
}
