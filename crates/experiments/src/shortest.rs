//! The shortest round-trip decimal form of an f64, byte for byte what
//! Rust's `{}` (Display) writes: the shortest digit string that reads back
//! as the same f64, the one closest to its exact value among those (a tie
//! goes to the larger magnitude, as Rust's Dragon4 fallback does), laid out
//! as a plain decimal without exponent (`0.0000001`, `1000000000000000000000`,
//! `-0`, `NaN`, `inf`, `-inf`).
//!
//! The digits come from the Schubfach method (R. Giulietti, "The Schubfach
//! way to render doubles", 2020): with v = c 2^q and its rounding interval
//! R_v, k = ⌊log₁₀ of the interval width⌋ makes at most one multiple of
//! 10^(k+1) lie in R_v and at least one multiple of 10^k; s = ⌊v 10^-k⌋ is
//! obtained by one 126-bit × 64-bit product with a power of ten rounded up
//! (g, a table built at compile time), rounded to odd so that the
//! comparisons with the interval ends stay exact. Written from the paper:
//! no digit-by-digit search, no big integers at run time. [`push_shortest`] is allocation-free when `out`
//! has room, and several times cheaper than `write!("{}")` (the sweep
//! prints 22 numbers per row).

/// The smallest decimal exponent k of the table (k = ⌊log₁₀(2^-1074)⌋).
const K_MIN: i32 = -324;
/// The largest decimal exponent k of the table (k = ⌊log₁₀(2^971)⌋).
const K_MAX: i32 = 292;
/// Limbs of the exact big integers of the table's generation (N = 1152
/// bits: 10^324 has 1077).
const LIMBS: usize = 18;

/// g(k) and r(k) for k = K_MIN…K_MAX (index k − K_MIN): 10^-k = β 2^r with
/// 2^125 ≤ β < 2^126 and g = ⌊β⌋ + 1, so (g − 1) 2^r ≤ 10^-k < g 2^r.
/// Generated at compile time from exact big integers (`pow10_table`).
pub(crate) static POW10: [(u128, i32); (K_MAX - K_MIN + 1) as usize] = pow10_table();

/// The bits of the big integer `p` (little-endian limbs) from bit `s` on,
/// 128 of them.
const fn bits_from(p: &[u64; LIMBS], s: usize) -> u128 {
    let (w, b) = (s / 64, (s % 64) as u32);
    const fn limb(p: &[u64; LIMBS], i: usize) -> u64 {
        if i < LIMBS {
            p[i]
        } else {
            0
        }
    }
    let (l0, l1, l2) = (limb(p, w), limb(p, w + 1), limb(p, w + 2));
    let (lo, hi) = if b == 0 {
        (l0, l1)
    } else {
        ((l0 >> b) | (l1 << (64 - b)), (l1 >> b) | (l2 << (64 - b)))
    };
    ((hi as u128) << 64) | lo as u128
}

/// The number of bits of `p` (0 for zero).
const fn bit_length(p: &[u64; LIMBS]) -> usize {
    let mut i = LIMBS;
    while i > 0 {
        i -= 1;
        if p[i] != 0 {
            return 64 * i + 64 - p[i].leading_zeros() as usize;
        }
    }
    0
}

/// p *= 10 (no overflow in the table's range).
const fn times_ten(p: &mut [u64; LIMBS]) {
    let mut carry = 0u128;
    let mut i = 0;
    while i < LIMBS {
        let x = p[i] as u128 * 10 + carry;
        p[i] = x as u64;
        carry = x >> 64;
        i += 1;
    }
}

/// [`POW10`] from exact integers: 10^m for m ≥ 0 by repeated
/// multiplication by ten, ⌊2^1152 / 10^|m|⌋ for m < 0 by repeated exact
/// division by ten (⌊⌊a/b⌋/c⌋ = ⌊a/(bc)⌋), then the top 126 bits plus one.
const fn pow10_table() -> [(u128, i32); (K_MAX - K_MIN + 1) as usize] {
    let mut table = [(0u128, 0i32); (K_MAX - K_MIN + 1) as usize];
    // m = -k ≥ 0: p = 10^m.
    let mut p = [0u64; LIMBS];
    p[0] = 1;
    let mut m = 0;
    while m <= -K_MIN {
        let len = bit_length(&p);
        let (g, r) = if len <= 126 {
            let v = ((p[1] as u128) << 64) | p[0] as u128;
            (v << (126 - len), len as i32 - 126)
        } else {
            (bits_from(&p, len - 126), len as i32 - 126)
        };
        table[(-m - K_MIN) as usize] = (g + 1, r);
        times_ten(&mut p);
        m += 1;
    }
    // m = -k < 0: y = ⌊2^N / 10^|m|⌋ with N = 64 LIMBS - 1 (fits).
    let n_bits = 64 * LIMBS - 1;
    let mut y = [0u64; LIMBS];
    y[LIMBS - 1] = 1 << 63;
    // 10^|m| has b bits, tracked exactly beside y.
    let mut d = [0u64; LIMBS];
    d[0] = 1;
    let mut a = 1;
    while a <= K_MAX {
        // y /= 10, d *= 10.
        let mut rem = 0u128;
        let mut i = LIMBS;
        while i > 0 {
            i -= 1;
            let x = (rem << 64) | y[i] as u128;
            y[i] = (x / 10) as u64;
            rem = x % 10;
        }
        times_ten(&mut d);
        // β = 2^(125 + b) / 10^a, so r = -(125 + b) and
        // ⌊β⌋ = ⌊y / 2^(N - 125 - b)⌋.
        let b = bit_length(&d);
        let g = bits_from(&y, n_bits - 125 - b);
        table[(a - K_MIN) as usize] = (g + 1, -(125 + b as i32));
        a += 1;
    }
    table
}

/// ⌊q log₁₀ 2⌋ for |q| ≤ 1100 (checked against exact powers in the tests).
#[inline(always)]
fn floor_log10_pow2(q: i32) -> i32 {
    ((q as i64 * 661_971_961_083) >> 41) as i32
}

/// ⌊log₁₀(¾ 2^q)⌋ for |q| ≤ 1100 (checked like [`floor_log10_pow2`]).
#[inline(always)]
fn floor_log10_three_quarters_pow2(q: i32) -> i32 {
    ((q as i64 * 661_971_961_083 - 274_743_187_321) >> 41) as i32
}

/// g x / 2^127 rounded to odd, as the Schubfach paper's `rop`: the floor,
/// with its lowest bit set when the fraction has a bit at or above 2^-63.
/// The bits below are not looked at: they hold g's rounding up (g − 10^-k
/// 2^-r < 1 and x < 2^64, so less than 2^-63), which must not make an
/// exact product look inexact; the paper shows a true fraction is never
/// that small.
#[inline(always)]
fn round_to_odd(g: u128, x: u64) -> u64 {
    let lo = (g as u64) as u128 * x as u128;
    let hi = (g >> 64) * x as u128;
    // ⌊g x / 2^64⌋, exact.
    let mid = hi + (lo >> 64);
    let floor = (mid >> 63) as u64;
    floor | u64::from(mid as u64 & ((1 << 63) - 1) != 0)
}

/// The decimal f 10^e of v = c 2^q (c > 0): shortest in the rounding
/// interval of v (bounds included iff c is even), closest to v among
/// those, ties up. `symmetric` is false for a power of two whose lower
/// neighbour is half as far as its upper one. f may end in zeros.
#[inline]
fn to_decimal(c: u64, q: i32, symmetric: bool) -> (u64, i32) {
    // 1 when the interval excludes its ends.
    let open = c & 1;
    let cb = c << 2;
    let cbr = cb + 2;
    let (cbl, k) = if symmetric {
        (cb - 2, floor_log10_pow2(q))
    } else {
        (cb - 1, floor_log10_three_quarters_pow2(q))
    };
    let (g, r) = POW10[(k - K_MIN) as usize];
    // 4 v 10^-k ≈ g (4c 2^h) / 2^127, h ∈ [2, 6].
    let h = q + r + 127;
    let vb = round_to_odd(g, cb << h);
    let vbl = round_to_odd(g, cbl << h);
    let vbr = round_to_odd(g, cbr << h);
    let s = vb >> 2;
    if s >= 10 {
        // The multiples of 10^(k+1) around v: at most one is in R_v.
        let sp = s / 10 * 10;
        let tp = sp + 10;
        let u_in = vbl + open <= sp << 2;
        let w_in = (tp << 2) + open <= vbr;
        if u_in != w_in {
            return (if u_in { sp } else { tp }, k);
        }
    }
    // s 10^k and (s+1) 10^k: at least one is in R_v.
    let t = s + 1;
    let u_in = vbl + open <= s << 2;
    let w_in = (t << 2) + open <= vbr;
    if u_in != w_in {
        return (if u_in { s } else { t }, k);
    }
    // Both: the closer to v; at the midpoint, the larger.
    let mid = (s + t) << 1;
    (if vb < mid { s } else { t }, k)
}

/// "00", "01", …, "99".
static PAIRS: [u8; 200] = {
    let mut t = [0u8; 200];
    let mut i = 0;
    while i < 100 {
        t[2 * i] = b'0' + (i / 10) as u8;
        t[2 * i + 1] = b'0' + (i % 10) as u8;
        i += 1;
    }
    t
};

/// Zeros for the layout (the longest run: 0.000…0005e-324 has 323).
static ZEROS: [u8; 330] = [b'0'; 330];

/// The longest output of [`push_shortest`] (`-0.` then 323 zeros and 17
/// digits).
pub const MAX_LEN: usize = 3 + 323 + 17;

/// Appends the shortest round-trip form of `x` to `out`, the same bytes as
/// `format!("{x}")` (module documentation).
#[inline]
pub fn push_shortest(out: &mut Vec<u8>, x: f64) {
    let bits = x.to_bits();
    let be = ((bits >> 52) & 0x7ff) as i32;
    let t = bits & ((1 << 52) - 1);
    if be == 0x7ff {
        out.extend_from_slice(if t != 0 {
            b"NaN"
        } else if bits >> 63 != 0 {
            b"-inf"
        } else {
            b"inf"
        });
        return;
    }
    if bits >> 63 != 0 {
        out.push(b'-');
    }
    if be == 0 && t == 0 {
        out.push(b'0');
        return;
    }
    let (f, e) = if be == 0 {
        to_decimal(t, -1074, true)
    } else {
        // A normal power of two (t = 0) has a lower neighbour half as far.
        to_decimal(t | 1 << 52, be - 1075, t != 0)
    };
    layout(out, f, e);
}

/// 10⁰ … 10¹⁹.
static POWERS: [u64; 20] = {
    let mut t = [1u64; 20];
    let mut i = 1;
    while i < 20 {
        t[i] = t[i - 1] * 10;
        i += 1;
    }
    t
};

/// Writes f 10^e (f > 0, at most 17 digits) as a plain decimal: the digits
/// without trailing zeros, the point or the zeros where e puts them. The
/// usual case (at most 32 bytes) is composed in a local buffer and
/// appended with fixed-size copies, which compile to a few moves.
#[inline]
fn layout(out: &mut Vec<u8>, f: u64, e: i32) {
    // The number of digits of f: ⌊log₁₀ f⌋ + 1 from its bit length
    // (1233/4096 ≈ log₁₀ 2), corrected by one comparison.
    let bits = 64 - f.leading_zeros() as usize;
    let mut len = (bits * 1233) >> 12;
    if f >= POWERS[len] {
        len += 1;
    }
    // The digits left-aligned in `d`, '0' after them.
    let mut d = [b'0'; 40];
    let mut i = len;
    let mut v = f;
    while v >= 100 {
        let pair = (v % 100) as usize;
        v /= 100;
        i -= 2;
        d[i..i + 2].copy_from_slice(&PAIRS[2 * pair..2 * pair + 2]);
    }
    if v >= 10 {
        d[..2].copy_from_slice(&PAIRS[2 * v as usize..2 * v as usize + 2]);
    } else {
        d[0] = b'0' + v as u8;
    }
    // Strip the trailing zeros (f > 0: the first digit is not one).
    let mut e = e;
    while d[len - 1] == b'0' {
        len -= 1;
        e += 1;
    }
    let len = len as i32;
    // The layout in `buf` (zeros where nothing else is written) and its
    // length, or the long cases piece by piece.
    let mut buf = [b'0'; 64];
    let total = if e >= 0 {
        if len + e > 40 {
            out.extend_from_slice(&d[..len as usize]);
            out.extend_from_slice(&ZEROS[..e as usize]);
            return;
        }
        buf[..20].copy_from_slice(&d[..20]);
        len + e
    } else if len + e > 0 {
        // The point after `point` digits.
        let point = (len + e) as usize;
        buf[..20].copy_from_slice(&d[..20]);
        buf[point] = b'.';
        buf[point + 1..point + 21].copy_from_slice(&d[point..point + 20]);
        len + 1
    } else {
        let zeros = -(len + e);
        if zeros > 40 {
            out.extend_from_slice(b"0.");
            out.extend_from_slice(&ZEROS[..zeros as usize]);
            out.extend_from_slice(&d[..len as usize]);
            return;
        }
        buf[1] = b'.';
        let at = 2 + zeros as usize;
        buf[at..at + 20].copy_from_slice(&d[..20]);
        2 + zeros + len
    } as usize;
    if total <= 32 {
        let old = out.len();
        out.extend_from_slice(&buf[..32]);
        out.truncate(old + total);
    } else {
        out.extend_from_slice(&buf[..total]);
    }
}

/// The shortest round-trip form of `x` as a new string (`format!("{x}")`'s
/// text; [`push_shortest`] without allocating).
pub fn to_shortest_string(x: f64) -> String {
    let mut v = Vec::with_capacity(24);
    push_shortest(&mut v, x);
    // Only ASCII digits, '.', '-' and the letters of NaN/inf are written.
    v.into_iter().map(char::from).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Little-endian u32 limbs, exact.
    #[derive(Clone, PartialEq, Eq, PartialOrd, Ord, Debug)]
    struct Big(Vec<u32>);

    impl Big {
        fn from_u128(mut x: u128) -> Self {
            let mut v = Vec::new();
            while x > 0 {
                v.push(x as u32);
                x >>= 32;
            }
            Big(v)
        }
        fn mul_small(&self, m: u32) -> Self {
            let mut carry = 0u64;
            let mut v: Vec<u32> = self
                .0
                .iter()
                .map(|&l| {
                    let x = l as u64 * m as u64 + carry;
                    carry = x >> 32;
                    x as u32
                })
                .collect();
            if carry > 0 {
                v.push(carry as u32);
            }
            Big(v).trim()
        }
        fn shl(&self, s: usize) -> Self {
            let mut v = vec![0u32; s / 32];
            v.extend_from_slice(&self.0);
            Big(v).mul_small(1 << (s % 32))
        }
        fn pow10(m: usize) -> Self {
            (0..m).fold(Big::from_u128(1), |b, _| b.mul_small(10))
        }
        fn trim(mut self) -> Self {
            while self.0.last() == Some(&0) {
                self.0.pop();
            }
            self
        }
        /// Numeric comparison (trimmed limbs, most significant first).
        fn cmp_num(&self, o: &Big) -> std::cmp::Ordering {
            let (a, b) = (self.clone().trim(), o.clone().trim());
            a.0.len()
                .cmp(&b.0.len())
                .then_with(|| a.0.iter().rev().cmp(b.0.iter().rev()))
        }
    }

    #[test]
    /// (g − 1) 2^r ≤ 10^-k < g 2^r and 2^125 < g ≤ 2^126, by exact
    /// multiplication (no division: independent of the generation).
    fn table_brackets_the_powers_of_ten() {
        use std::cmp::Ordering::*;
        for k in K_MIN..=K_MAX {
            let (g, r) = POW10[(k - K_MIN) as usize];
            assert!(g > 1 << 125 && g <= 1 << 126, "k {k}");
            let (lo, hi) = (Big::from_u128(g - 1), Big::from_u128(g));
            if k <= 0 {
                // 10^m against g 2^r; r may be negative for small m.
                let p = Big::pow10((-k) as usize);
                let (p, lo, hi) = if r >= 0 {
                    (p, lo.shl(r as usize), hi.shl(r as usize))
                } else {
                    (p.shl((-r) as usize), lo, hi)
                };
                assert_ne!(lo.cmp_num(&p), Greater, "k {k}");
                assert_eq!(p.cmp_num(&hi), Less, "k {k}");
            } else {
                // 10^-k = 2^-r / (2^-r 10^k): compare 2^-r with g 10^k.
                let two = Big::from_u128(1).shl((-r) as usize);
                let mul = |b: &Big| b.mul_pow10(k as usize);
                assert_ne!(mul(&lo).cmp_num(&two), Greater, "k {k}");
                assert_eq!(two.cmp_num(&mul(&hi)), Less, "k {k}");
            }
        }
    }

    #[test]
    /// 10^k ≤ 2^q < 10^(k+1) and 10^k ≤ ¾ 2^q < 10^(k+1), exactly (all
    /// sides times 4 · 2^A · 10^B to make them integers).
    fn decimal_exponents_are_floors() {
        use std::cmp::Ordering::*;
        for q in -1100i32..=1100 {
            for (k, num) in [
                (floor_log10_pow2(q), 4u128),
                (floor_log10_three_quarters_pow2(q), 3),
            ] {
                let (a, b) = ((-q).max(0) as usize, (-k).max(0) as usize);
                let v = Big::from_u128(num)
                    .shl((q + a as i32) as usize)
                    .mul_pow10(b);
                let lo = Big::pow10((k + b as i32) as usize).shl(a + 2);
                let hi = lo.mul_small(10);
                assert_ne!(lo.cmp_num(&v), Greater, "q {q} k {k} num {num}");
                assert_eq!(v.cmp_num(&hi), Less, "q {q} k {k} num {num}");
            }
        }
    }

    impl Big {
        fn mul_pow10(&self, m: usize) -> Self {
            (0..m).fold(self.clone(), |b, _| b.mul_small(10))
        }
    }

    /// Asserts byte identity with Display for `x`, reusing the buffers.
    fn check(x: f64, mine: &mut Vec<u8>, std: &mut String) {
        use std::fmt::Write as _;
        mine.clear();
        std.clear();
        push_shortest(mine, x);
        write!(std, "{x}").unwrap();
        assert_eq!(
            mine.as_slice(),
            std.as_bytes(),
            "{x:e} (bits {:#x})",
            x.to_bits()
        );
    }

    #[test]
    /// The special values, the extremes and every power of two.
    fn special_values_and_powers_of_two() {
        let (mut a, mut b) = (Vec::new(), String::new());
        for x in [
            0.0,
            -0.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            -f64::NAN,
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
            f64::MAX,
            f64::MIN,
            f64::EPSILON,
            f64::from_bits(1),
            f64::from_bits(2),
            f64::from_bits(3),
            f64::from_bits((1 << 52) - 1),
            1e-7,
            1e21,
            1e22,
            1e23,
            0.1,
            0.3,
            1.0,
            123456789.0,
            9007199254740993.0,
        ] {
            check(x, &mut a, &mut b);
        }
        for e in -1074..=1023 {
            let x = if e < -1022 {
                f64::from_bits(1 << (e + 1074))
            } else {
                f64::from_bits(((e + 1023) as u64) << 52)
            };
            assert_eq!(x.log2(), e as f64);
            check(x, &mut a, &mut b);
            check(-x, &mut a, &mut b);
        }
        // The ends of every binade and their neighbours.
        for be in 0u64..2047 {
            for t in [0, 1, 2, (1 << 52) - 2, (1 << 52) - 1] {
                check(f64::from_bits(be << 52 | t), &mut a, &mut b);
            }
        }
        // The smallest subnormals, exhaustively.
        for t in 1..200_000u64 {
            check(f64::from_bits(t), &mut a, &mut b);
        }
    }

    /// xorshift64*: a test-local generator.
    fn next(state: &mut u64) -> u64 {
        *state ^= *state >> 12;
        *state ^= *state << 25;
        *state ^= *state >> 27;
        state.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    /// `release` cases in release mode, `debug` in a debug build.
    fn cases(debug: usize, release: usize) -> usize {
        if cfg!(debug_assertions) {
            debug
        } else {
            release
        }
    }

    /// `count` random bit patterns from `seed`.
    fn random_patterns(seed: u64, count: usize) {
        let (mut a, mut b) = (Vec::new(), String::new());
        let mut s = seed;
        for _ in 0..count {
            check(f64::from_bits(next(&mut s)), &mut a, &mut b);
        }
    }

    #[test]
    /// Random bit patterns over all exponents (subnormals, NaNs and
    /// infinities included): 10⁷ in release mode over the two tests.
    fn random_bit_patterns() {
        random_patterns(0x9e37_79b9_7f4a_7c15, cases(100_000, 5_000_000));
    }

    #[test]
    /// [`random_bit_patterns`] from another seed (runs beside it).
    fn more_random_bit_patterns() {
        random_patterns(0x0123_4567_89ab_cdef, cases(100_000, 5_000_000));
    }

    #[test]
    /// Decimals with few digits, k × 10^e (and their neighbours), which
    /// stress the choice of the shortest and of the closest.
    fn short_decimals() {
        let count = cases(100_000, 2_000_000);
        let (mut a, mut b) = (Vec::new(), String::new());
        let mut s = 0x2545_f491_4f6c_dd1d;
        for i in 0..count {
            let r = next(&mut s);
            let digits = 1 + (r % 17) as u32;
            let k = (r >> 8) % 10u64.pow(digits);
            let e = ((r >> 40) % 660) as i32 - 340;
            let x: f64 = format!("{k}e{e}").parse().unwrap();
            check(x, &mut a, &mut b);
            let bits = x.to_bits();
            if i % 4 == 0 && bits > 0 && bits < 0x7ff0_0000_0000_0000 {
                check(f64::from_bits(bits - 1), &mut a, &mut b);
                check(f64::from_bits(bits + 1), &mut a, &mut b);
            }
        }
    }

    #[test]
    fn string_form_matches_display() {
        for x in [1.5, -2.25e-300, 6.02214076e23] {
            assert_eq!(to_shortest_string(x), x.to_string());
        }
    }
}
