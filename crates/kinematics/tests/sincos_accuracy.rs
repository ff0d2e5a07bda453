//! `sincos::sin_cos` against the library's `f64::sin` and `f64::cos` (an
//! independent implementation): every result within 1 ulp, on more than
//! 10⁷ arguments — uniform in [−4π, 4π], log-uniform magnitudes from 1e-300
//! to past the reduction limit, exact multiples of π/4 and their
//! neighbours, ±0, subnormals, ±∞ and NaN. Prints the largest difference
//! and the fraction of results that differ at all.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use spacearm_kinematics::sincos::{sin_cos, SIN_COS_REDUCTION_LIMIT};

/// A double's position on the number line in ulps (−0 and +0 both 0).
fn ordinal(x: f64) -> i64 {
    let b = x.to_bits() as i64;
    if b < 0 {
        -(b & i64::MAX)
    } else {
        b
    }
}

/// Distance in ulps of `ours` from `std` (0 when both are NaN).
fn ulps(ours: f64, std: f64) -> u64 {
    if ours.is_nan() || std.is_nan() {
        return if ours.is_nan() && std.is_nan() {
            0
        } else {
            u64::MAX
        };
    }
    ordinal(ours).abs_diff(ordinal(std))
}

#[derive(Default)]
struct Tally {
    count: u64,
    differ: u64,
    max: u64,
    worst: f64,
}

impl Tally {
    fn check(&mut self, x: f64) {
        let (s, c) = sin_cos(x);
        for d in [ulps(s, x.sin()), ulps(c, x.cos())] {
            self.count += 1;
            if d > 0 {
                self.differ += 1;
            }
            if d > self.max {
                self.max = d;
                self.worst = x;
            }
        }
    }

    fn report(&self, what: &str) {
        println!(
            "{what}: {} results, {:.3e} of them differ from std, max {} ulp (at x = {:e})",
            self.count,
            self.differ as f64 / self.count as f64,
            self.max,
            self.worst
        );
        assert!(
            self.max <= 1,
            "{what}: {} ulp from std at x = {:e}",
            self.max,
            self.worst
        );
    }
}

#[test]
fn uniform_in_four_turns() {
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let mut t = Tally::default();
    let b = 4.0 * std::f64::consts::PI;
    for _ in 0..5_000_000 {
        t.check(rng.random_range(-b..b));
    }
    t.report("uniform [-4π, 4π]");
}

#[test]
fn log_uniform_magnitudes() {
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let mut t = Tally::default();
    // From 1e-300 to 1e3 times the reduction limit (the fallback beyond it).
    let (lo, hi) = (1e-300f64.ln(), (SIN_COS_REDUCTION_LIMIT * 1e3).ln());
    for _ in 0..4_000_000 {
        let x = rng.random_range(lo..hi).exp();
        t.check(if rng.random::<bool>() { x } else { -x });
    }
    // Around the limit itself.
    for _ in 0..200_000 {
        let x = SIN_COS_REDUCTION_LIMIT * rng.random_range(0.999..1.001);
        t.check(x);
        t.check(-x);
    }
    t.report("log-uniform |x| in [1e-300, 2e9]");
}

#[test]
fn multiples_of_a_quarter_turn_and_their_neighbours() {
    let mut t = Tally::default();
    for m in -100_000i64..=100_000 {
        let x = m as f64 * std::f64::consts::FRAC_PI_4;
        t.check(x);
        let mut up = x;
        let mut down = x;
        for _ in 0..3 {
            up = f64::from_bits(ordinal_step(up, 1));
            down = f64::from_bits(ordinal_step(down, -1));
            t.check(up);
            t.check(down);
        }
    }
    // Multiples far out: k = 26 j up to 1.3·10⁶, x up to 2.04·10⁶, just
    // inside the reduction limit 2²¹ (not the library fallback beyond it).
    for j in 0..50_000i64 {
        let x = (j * 26) as f64 * std::f64::consts::FRAC_PI_2;
        t.check(x);
        t.check(f64::from_bits(ordinal_step(x, 1)));
        t.check(f64::from_bits(ordinal_step(x, -1)));
    }
    t.report("multiples of π/4 and neighbours");
}

/// The double `steps` ulps above (below) `x`, in bits.
fn ordinal_step(x: f64, steps: i64) -> u64 {
    let o = ordinal(x) + steps;
    if o < 0 {
        (-o) as u64 | (1 << 63)
    } else {
        o as u64
    }
}

#[test]
fn zeros_subnormals_and_non_finite() {
    let (s, c) = sin_cos(0.0);
    assert!(s == 0.0 && s.is_sign_positive() && c == 1.0);
    let (s, c) = sin_cos(-0.0);
    assert!(
        s == 0.0 && s.is_sign_negative() && c == 1.0,
        "sin(-0) = {s}"
    );
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let mut t = Tally::default();
    for _ in 0..1_000_000 {
        // Subnormal: exponent field 0, random fraction and sign.
        let bits = rng.random::<u64>() & 0x800f_ffff_ffff_ffff;
        let x = f64::from_bits(bits);
        t.check(x);
        assert_eq!(sin_cos(x).0.to_bits(), x.sin().to_bits(), "sin {x:e}");
    }
    t.check(f64::MIN_POSITIVE);
    t.check(-f64::MIN_POSITIVE);
    t.check(f64::MAX);
    t.check(f64::MIN);
    t.report("±0 and subnormals");
    for x in [f64::INFINITY, f64::NEG_INFINITY, f64::NAN, -f64::NAN] {
        let (s, c) = sin_cos(x);
        assert!(s.is_nan() && c.is_nan(), "sin_cos({x}) = ({s}, {c})");
    }
}
