//! Where the newlines of a text are, found 64 bytes at a time. FOON lines
//! are short (15 bytes on average), so a search that starts afresh at each
//! line spends more on starting than on searching; here one pass over a
//! window of 64 bytes gives a bit per newline, and each line end is then a
//! count of trailing zeros.

/// The positions of the `\n` bytes of a text, in order.
pub struct Newlines<'a> {
    bytes: &'a [u8],
    /// Start of the window `mask` describes.
    base: usize,
    /// Bit `i` set: a newline at `base + i` not handed out yet.
    mask: u64,
}

impl<'a> Newlines<'a> {
    /// The newlines of `bytes`.
    pub fn new(bytes: &'a [u8]) -> Self {
        Newlines {
            bytes,
            base: 0,
            mask: window(bytes, 0),
        }
    }
}

impl Iterator for Newlines<'_> {
    type Item = usize;

    #[inline]
    fn next(&mut self) -> Option<usize> {
        while self.mask == 0 {
            self.base += 64;
            if self.base >= self.bytes.len() {
                return None;
            }
            self.mask = window(self.bytes, self.base);
        }
        let at = self.base + self.mask.trailing_zeros() as usize;
        self.mask &= self.mask - 1;
        Some(at)
    }
}

/// A bit per newline among the 64 bytes from `base` (fewer at the end).
#[inline]
fn window(bytes: &[u8], base: usize) -> u64 {
    match bytes.get(base..base + 64) {
        Some(w) => full_window(w.try_into().expect("64 bytes")),
        None => bytes
            .get(base..)
            .unwrap_or_default()
            .iter()
            .enumerate()
            .filter(|&(_, &c)| c == b'\n')
            .fold(0, |m, (i, _)| m | 1 << i),
    }
}

/// A bit per newline of `w`: on x86-64 with the SSE2 instructions every
/// such processor has (sixteen bytes compared at once), elsewhere eight at
/// a time in a plain word.
#[cfg(target_arch = "x86_64")]
fn full_window(w: &[u8; 64]) -> u64 {
    use std::arch::x86_64::{
        __m128i, _mm_cmpeq_epi8, _mm_loadu_si128, _mm_movemask_epi8, _mm_set1_epi8,
    };
    let mut mask = 0u64;
    for k in 0..4 {
        let sixteen: &[u8; 16] = w[16 * k..16 * k + 16].try_into().expect("16 bytes");
        // SAFETY: SSE2 is part of x86-64, so these instructions exist on
        // every processor this code runs on; the load reads the 16 bytes of
        // `sixteen`, a valid array, and needs no alignment.
        let bits = unsafe {
            let v = _mm_loadu_si128(sixteen.as_ptr().cast::<__m128i>());
            _mm_movemask_epi8(_mm_cmpeq_epi8(v, _mm_set1_epi8(b'\n' as i8))) as u16
        };
        mask |= (bits as u64) << (16 * k);
    }
    mask
}

#[cfg(not(target_arch = "x86_64"))]
fn full_window(w: &[u8; 64]) -> u64 {
    let mut mask = 0;
    for k in 0..8 {
        let word = u64::from_le_bytes(w[8 * k..8 * k + 8].try_into().expect("8 bytes"));
        mask |= newline_bits(word) << (8 * k);
    }
    mask
}

/// Bit `i` set where byte `i` of `word` (little-endian) is `\n`.
#[cfg(any(test, not(target_arch = "x86_64")))]
fn newline_bits(word: u64) -> u64 {
    const LOW7: u64 = 0x7f7f_7f7f_7f7f_7f7f;
    let x = word ^ 0x0a0a_0a0a_0a0a_0a0a;
    // The high bit of each byte that is zero in `x`, with no carry from
    // one byte into the next.
    let zero = !(((x & LOW7) + LOW7) | x) & !LOW7;
    // Gathers the eight high bits into the top byte, byte i to bit 56 + i.
    ((zero >> 7).wrapping_mul(0x0102_0408_1020_4080)) >> 56
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plain(bytes: &[u8]) -> Vec<usize> {
        (0..bytes.len()).filter(|&i| bytes[i] == b'\n').collect()
    }

    /// Bytes near `\n` in value (0x0a with one bit changed, 0x8a) are the
    /// ones a carry or a sign would confuse.
    fn tricky(len: usize, seed: &mut u64) -> Vec<u8> {
        let palette = [
            b'\n',
            b'\n',
            0x0b,
            0x08,
            0x8a,
            0x0a ^ 0x80,
            0,
            0xff,
            b'O',
            b'\t',
        ];
        (0..len)
            .map(|_| {
                *seed ^= *seed << 13;
                *seed ^= *seed >> 7;
                *seed ^= *seed << 17;
                palette[(*seed % palette.len() as u64) as usize]
            })
            .collect()
    }

    #[test]
    fn every_newline_is_found_whatever_the_bytes_around_it() {
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        for len in 0..300 {
            let bytes = tricky(len, &mut seed);
            assert_eq!(Newlines::new(&bytes).collect::<Vec<_>>(), plain(&bytes));
        }
        let all = vec![b'\n'; 200];
        assert_eq!(Newlines::new(&all).count(), 200);
        assert_eq!(Newlines::new(b"").count(), 0);
    }

    #[test]
    fn the_word_at_a_time_search_agrees() {
        let mut seed = 99u64;
        for _ in 0..2000 {
            let bytes = tricky(8, &mut seed);
            let word = u64::from_le_bytes(bytes[..].try_into().unwrap());
            let want = plain(&bytes).iter().fold(0, |m, &i| m | 1 << i);
            assert_eq!(newline_bits(word), want);
        }
    }
}
