//! The progress bar of `spacearm simulate`.

use super::*;

// ---------------------------------------------------------------------------
// Progress
// ---------------------------------------------------------------------------

/// A progress bar on standard error, drawn only when standard error is a
/// terminal, not `quiet`, and the work lasts longer than [`Progress::DELAY`].
/// Cheap to update from any thread (positions are quantized to 1/1000).
pub(crate) struct Progress {
    bar: ProgressBar,
    enabled: bool,
    start: Instant,
    shown: AtomicBool,
    next: AtomicU64,
}

impl Progress {
    /// How long a run must last before the bar appears (s).
    const DELAY: f64 = 0.5;
    const STEPS: u64 = 1000;

    /// A bar for work measured in `what` (a label).
    pub fn new(quiet: bool, what: &'static str) -> Self {
        let bar = ProgressBar::with_draw_target(Some(Self::STEPS), ProgressDrawTarget::hidden());
        if let Ok(style) = ProgressStyle::with_template(
            "{prefix} [{elapsed_precise}] {wide_bar} {percent:>3}% eta {eta}",
        ) {
            bar.set_style(style);
        }
        bar.set_prefix(what);
        Self {
            bar,
            enabled: !quiet && std::io::stderr().is_terminal(),
            start: Instant::now(),
            shown: AtomicBool::new(false),
            next: AtomicU64::new(0),
        }
    }

    /// Reports the fraction `f` ∈ [0, 1] done.
    pub fn set_fraction(&self, f: f64) {
        if !self.enabled {
            return;
        }
        let pos = (f.clamp(0.0, 1.0) * Self::STEPS as f64) as u64;
        if pos < self.next.load(Ordering::Relaxed) {
            return;
        }
        self.next.store(pos + 1, Ordering::Relaxed);
        if !self.shown.load(Ordering::Relaxed)
            && self.start.elapsed().as_secs_f64() > Self::DELAY
            && !self.shown.swap(true, Ordering::Relaxed)
        {
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
        }
        self.bar.set_position(pos);
    }

    /// Removes the bar.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

/// Progress of a simulation over [0, duration].
pub(crate) struct SimProgress<'p> {
    pub(crate) progress: &'p Progress,
    pub(crate) duration: f64,
}

impl SimProgress<'_> {
    pub(crate) fn tick(&self, t: f64) {
        self.progress.set_fraction(t / self.duration);
    }
}
