//! GPU time per variant, measured so it can be trusted: the variants run round-robin over many
//! rounds after a warm-up ([`interleave`]), so a change of load falls on all of them alike;
//! each figure is a median over the rounds with a bootstrap confidence interval
//! ([`bootstrap_median`]). Per pass from GPU timestamps, or for the whole run from the host
//! wall clock where the adapter has no timestamps. The AO passes (everything but the composite
//! or visibility pass) are summed apart: they are what a variant costs.

use std::time::Instant;

use serde::Serialize;

use crate::error::Result;
use crate::gpu::RunTiming;
use crate::rng::SplitMix64;

/// The bootstrap's resamples and its fixed seed: the same rounds give the same intervals.
pub const BOOTSTRAP_RESAMPLES: usize = 2000;
pub const BOOTSTRAP_SEED: u64 = 0x5eed_b007_57a9_0018;
const CHECK_RESAMPLES: usize = 500;
/// The intervals' coverage.
pub const CONFIDENCE: f64 = 0.95;

#[derive(Debug, Clone, Serialize)]
pub struct Timing {
    pub source: String,
    /// Timed rounds (one run of every pass each).
    pub runs: usize,
    /// Empty without GPU timestamps.
    pub passes: Vec<PassTime>,
    /// The AO passes summed per round (the whole run's wall time without timestamps): what
    /// the frontier ranks by.
    pub ao: Stat,
    /// The composite (or visibility) pass alone; zeros without timestamps.
    pub composite: Stat,
    /// Every pass summed per round (host wall time without timestamps).
    pub total: Stat,
    /// Host wall time per round, submit to timestamps read back.
    pub wall: Stat,
}

#[derive(Debug, Clone, Serialize)]
pub struct PassTime {
    pub pass: String,
    /// Counted in [`Timing::ao`].
    pub ao_work: bool,
    #[serde(flatten)]
    pub time: Stat,
}

/// Min, median and the median's confidence interval [lo, hi], in ns.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct Stat {
    pub min_ns: u64,
    pub median_ns: u64,
    pub lo_ns: u64,
    pub hi_ns: u64,
}

impl Stat {
    /// Half the interval's width over the median (0 for a zero median).
    pub fn relative_half_width(&self) -> f64 {
        if self.median_ns == 0 {
            return 0.0;
        }
        (self.hi_ns - self.lo_ns) as f64 / 2.0 / self.median_ns as f64
    }

    /// Whether two intervals share a point.
    pub fn overlaps(&self, other: &Stat) -> bool {
        self.lo_ns <= other.hi_ns && other.lo_ns <= self.hi_ns
    }
}

#[derive(Debug, Clone, Copy, Serialize)]
pub struct MinMedian {
    pub min_ns: u64,
    pub median_ns: u64,
}

/// Min and median (mean of the middle two for an even count); zeros when empty.
pub fn min_median(values: &[u64]) -> MinMedian {
    let mut v = values.to_vec();
    v.sort_unstable();
    MinMedian { min_ns: v.first().copied().unwrap_or(0), median_ns: median_sorted(&v) }
}

fn median_sorted(v: &[u64]) -> u64 {
    let n = v.len();
    match n {
        0 => 0,
        _ if n % 2 == 1 => v[n / 2],
        _ => (v[n / 2 - 1] + v[n / 2]) / 2,
    }
}

/// The median with a percentile-bootstrap interval at [`CONFIDENCE`]: `resamples` draws of
/// `values.len()` values with replacement, seeded by `seed`. The interval is widened to hold
/// the median itself where the bootstrap's discreteness would leave it just outside.
pub fn bootstrap_median(values: &[u64], resamples: usize, seed: u64) -> Stat {
    let MinMedian { min_ns, median_ns } = min_median(values);
    let n = values.len();
    if n < 2 || resamples == 0 {
        return Stat { min_ns, median_ns, lo_ns: median_ns, hi_ns: median_ns };
    }
    let mut rng = SplitMix64(seed);
    let mut sample = vec![0u64; n];
    let mut medians: Vec<u64> = (0..resamples)
        .map(|_| {
            for s in sample.iter_mut() {
                *s = values[(rng.next_u64() % n as u64) as usize];
            }
            sample.sort_unstable();
            median_sorted(&sample)
        })
        .collect();
    medians.sort_unstable();
    let tail = (1.0 - CONFIDENCE) / 2.0;
    let at = |q: f64| medians[((resamples - 1) as f64 * q).round() as usize];
    Stat { min_ns, median_ns, lo_ns: at(tail).min(median_ns), hi_ns: at(1.0 - tail).max(median_ns) }
}

fn stat(values: &[u64]) -> Stat {
    bootstrap_median(values, BOOTSTRAP_RESAMPLES, BOOTSTRAP_SEED)
}

/// The AO time of one round: the AO passes summed, or the wall time without timestamps.
pub fn ao_ns(run: &RunTiming, is_ao_work: &dyn Fn(&str) -> bool) -> u64 {
    if run.pass_ns.is_empty() {
        run.wall_ns
    } else {
        run.pass_ns.iter().filter(|(p, _)| is_ao_work(p)).map(|(_, ns)| ns).sum()
    }
}

/// One variant's rounds as medians and intervals; `is_ao_work` says which passes are AO.
pub fn timing(runs: &[RunTiming], is_ao_work: &dyn Fn(&str) -> bool) -> Timing {
    let gpu_times = !runs.is_empty() && runs.iter().all(|r| !r.pass_ns.is_empty());
    let wall: Vec<u64> = runs.iter().map(|r| r.wall_ns).collect();
    let mut passes = Vec::new();
    let (total, ao, composite) = if gpu_times {
        for (i, (name, _)) in runs[0].pass_ns.iter().enumerate() {
            let ns: Vec<u64> = runs.iter().filter_map(|r| r.pass_ns.get(i).map(|p| p.1)).collect();
            passes.push(PassTime { pass: name.clone(), ao_work: is_ao_work(name), time: stat(&ns) });
        }
        let sum = |keep: &dyn Fn(&str) -> bool| -> Vec<u64> {
            runs.iter().map(|r| r.pass_ns.iter().filter(|(p, _)| keep(p)).map(|p| p.1).sum()).collect()
        };
        (stat(&sum(&|_| true)), stat(&sum(is_ao_work)), stat(&sum(&|p| !is_ao_work(p))))
    } else {
        (stat(&wall), stat(&wall), Stat::default())
    };
    Timing {
        source: if gpu_times { "gpu timestamps" } else { "host wall clock" }.into(),
        runs: runs.len(),
        passes,
        ao,
        composite,
        total,
        wall: stat(&wall),
    }
}

/// When [`interleave`] stops: after `min_rounds` timed rounds, once every entry's interval is
/// within `target_ci` (relative half-width) of its median, or `max_seconds` of timing have
/// passed, or after `max_rounds`.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Schedule {
    pub warmup_rounds: usize,
    pub min_rounds: usize,
    pub max_rounds: usize,
    pub max_seconds: f64,
    pub target_ci: f64,
}

impl Default for Schedule {
    fn default() -> Schedule {
        Schedule { warmup_rounds: 1, min_rounds: 10, max_rounds: 1000, max_seconds: 60.0, target_ci: 0.02 }
    }
}

/// Why the timing stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Stop {
    /// Every interval within the target.
    Target,
    /// The time budget was spent first.
    Budget,
    MaxRounds,
}

impl Stop {
    pub fn describe(self) -> &'static str {
        match self {
            Stop::Target => "every interval within the target",
            Stop::Budget => "time budget spent",
            Stop::MaxRounds => "round limit reached",
        }
    }
}

/// What [`interleave`] measured: per entry, its samples in round order.
#[derive(Debug, Clone)]
pub struct Rounds<S> {
    pub samples: Vec<Vec<S>>,
    pub rounds: usize,
    pub seconds: f64,
    pub stop: Stop,
}

/// Runs `n` entries round-robin: `warmup_rounds` untimed rounds, then timed rounds until the
/// schedule says stop. Each round starts one entry further on, so no entry always follows the
/// same one. `key` is the figure whose interval must reach the target.
pub fn interleave<S>(
    n: usize,
    schedule: &Schedule,
    mut run: impl FnMut(usize) -> Result<S>,
    key: impl Fn(usize, &S) -> u64,
    mut on_round: impl FnMut(usize),
) -> Result<Rounds<S>> {
    for _ in 0..schedule.warmup_rounds {
        for i in 0..n {
            run(i)?;
        }
    }
    let mut samples: Vec<Vec<S>> = (0..n).map(|_| Vec::new()).collect();
    let start = Instant::now();
    let mut rounds = 0;
    let mut checked = 0;
    let stop = loop {
        for k in 0..n {
            let i = (rounds + k) % n;
            samples[i].push(run(i)?);
        }
        rounds += 1;
        on_round(rounds);
        if rounds < schedule.min_rounds.max(1) {
            continue;
        }
        // The check costs a bootstrap per entry: made at the minimum, then every tenth more
        // rounds, with fewer resamples than the reported intervals.
        if rounds >= checked + (checked / 10).max(1) {
            checked = rounds;
            let tight = samples.iter().enumerate().all(|(i, s)| {
                let values: Vec<u64> = s.iter().map(|x| key(i, x)).collect();
                bootstrap_median(&values, CHECK_RESAMPLES, BOOTSTRAP_SEED).relative_half_width() <= schedule.target_ci
            });
            if tight {
                break Stop::Target;
            }
        }
        // The round limit first: a run that reaches it says so whatever the clock says.
        if rounds >= schedule.max_rounds {
            break Stop::MaxRounds;
        }
        if start.elapsed().as_secs_f64() >= schedule.max_seconds {
            break Stop::Budget;
        }
    };
    Ok(Rounds { samples, rounds, seconds: start.elapsed().as_secs_f64(), stop })
}

/// How far a control's twin lands from it: the run's noise.
#[derive(Debug, Clone, Serialize)]
pub struct Noise {
    pub variant: String,
    pub twin: String,
    pub variant_ao: Stat,
    pub twin_ao: Stat,
    /// Twin median over the variant's median (AO time).
    pub ratio: f64,
    pub intervals_overlap: bool,
}

impl Noise {
    pub fn new(variant: &str, twin: &str, variant_ao: Stat, twin_ao: Stat) -> Noise {
        Noise {
            variant: variant.to_owned(),
            twin: twin.to_owned(),
            variant_ao,
            twin_ao,
            ratio: twin_ao.median_ns as f64 / variant_ao.median_ns.max(1) as f64,
            intervals_overlap: variant_ao.overlaps(&twin_ao),
        }
    }

    /// One line for the summary, the notes and the report.
    pub fn describe(&self) -> String {
        format!(
            "noise control: `{}` run twice as separate entries; the twin's AO median is x{:.3} the original's ({} and {} ms), intervals {}",
            self.variant,
            self.ratio,
            interval_ms(&self.variant_ao),
            interval_ms(&self.twin_ao),
            if self.intervals_overlap { "overlap" } else { "do NOT overlap: the machine was not steady" }
        )
    }
}

/// `median [lo, hi]` in ms.
pub fn interval_ms(s: &Stat) -> String {
    format!("{} [{}, {}]", ms(s.median_ns), ms(s.lo_ns), ms(s.hi_ns))
}

pub fn ms(ns: u64) -> String {
    let v = ns as f64 / 1e6;
    if v >= 100.0 {
        format!("{v:.0}")
    } else if v >= 10.0 {
        format!("{v:.1}")
    } else {
        format!("{v:.2}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bootstrap_interval_holds_the_median_and_narrows_with_more_rounds() {
        // A synthetic spread: 100 +- 10 with a slow outlier every tenth round.
        let values = |n: usize| -> Vec<u64> {
            (0..n).map(|i| if i % 10 == 9 { 300 } else { 90 + (i as u64 * 7) % 21 }).collect()
        };
        let small = bootstrap_median(&values(20), 2000, 1);
        let large = bootstrap_median(&values(400), 2000, 1);
        for s in [small, large] {
            assert!(s.lo_ns <= s.median_ns && s.median_ns <= s.hi_ns, "{s:?}");
            assert!(s.lo_ns >= 90 && s.hi_ns <= 110, "the outliers do not drag the median's interval: {s:?}");
        }
        assert!(small.hi_ns > small.lo_ns, "a spread gives a width: {small:?}");
        assert!(large.hi_ns - large.lo_ns < small.hi_ns - small.lo_ns, "{small:?} {large:?}");
        // The seed fixes it: the same data, the same interval.
        assert_eq!(bootstrap_median(&values(20), 2000, 1), small);
        // Constant data has a zero-width interval; one value is its own interval.
        let flat = bootstrap_median(&[5; 30], 500, 2);
        assert_eq!((flat.lo_ns, flat.median_ns, flat.hi_ns), (5, 5, 5));
        assert_eq!(bootstrap_median(&[7], 500, 2), Stat { min_ns: 7, median_ns: 7, lo_ns: 7, hi_ns: 7 });
        assert_eq!(bootstrap_median(&[], 500, 2), Stat::default());
    }

    #[test]
    fn ao_time_leaves_out_the_composite() {
        let run = |ao: u64, blur: u64, composite: u64| RunTiming {
            pass_ns: vec![("ao".into(), ao), ("blur".into(), blur), ("composite".into(), composite)],
            wall_ns: 10_000,
        };
        let runs = [run(100, 20, 50), run(110, 20, 60), run(90, 20, 40)];
        let t = timing(&runs, &|p| p != "composite");
        assert_eq!((t.ao.median_ns, t.composite.median_ns, t.total.median_ns), (120, 50, 170));
        assert_eq!(t.passes.iter().map(|p| p.ao_work).collect::<Vec<_>>(), [true, true, false]);
        assert_eq!(t.source, "gpu timestamps");
        // Without timestamps every figure is the wall time.
        let wall = [RunTiming { pass_ns: vec![], wall_ns: 500 }];
        let t = timing(&wall, &|_| true);
        assert_eq!((t.ao.median_ns, t.total.median_ns, t.source.as_str()), (500, 500, "host wall clock"));
    }

    #[test]
    fn interleave_alternates_and_stops_on_target_or_rounds() {
        // Entry 1 is noisy, entry 0 flat: with a loose target the flat one alone does not stop it.
        let mut order = Vec::new();
        let schedule = Schedule { warmup_rounds: 1, min_rounds: 3, max_rounds: 8, max_seconds: 1e9, target_ci: 0.01 };
        let mut calls = 0u64;
        let r = interleave(
            2,
            &schedule,
            |i| {
                order.push(i);
                calls += 1;
                Ok(if i == 0 { 100 } else { 50 + (calls * 37) % 100 })
            },
            |_, &v| v,
            |_| {},
        )
        .unwrap();
        assert_eq!((r.rounds, r.stop), (8, Stop::MaxRounds));
        assert_eq!(r.samples.iter().map(Vec::len).collect::<Vec<_>>(), [8, 8]);
        // Warm-up 0 1, then rounds starting at 0, 1, 0, ...
        assert_eq!(&order[..8], &[0, 1, 0, 1, 1, 0, 0, 1]);
        // Flat data meets any target at the minimum.
        let r = interleave(3, &schedule, |_| Ok(7u64), |_, &v| v, |_| {}).unwrap();
        assert_eq!((r.rounds, r.stop), (3, Stop::Target));
        // A spent budget stops it at the minimum too.
        let spent = Schedule { max_seconds: 0.0, ..schedule };
        let r = interleave(2, &spent, |i| Ok(i as u64 * 13 + calls), |_, &v| v, |_| {}).unwrap();
        assert_eq!(r.rounds, 3);
    }

    #[test]
    fn noise_says_whether_the_twin_overlaps() {
        let s = |lo, m, hi| Stat { min_ns: lo, median_ns: m, lo_ns: lo, hi_ns: hi };
        let n = Noise::new("a", "a-twin", s(90, 100, 110), s(105, 108, 120));
        assert!(n.intervals_overlap && (n.ratio - 1.08).abs() < 1e-12, "{n:?}");
        let n = Noise::new("a", "a-twin", s(90, 100, 110), s(111, 115, 120));
        assert!(!n.intervals_overlap && n.describe().contains("NOT overlap"), "{n:?}");
    }
}
