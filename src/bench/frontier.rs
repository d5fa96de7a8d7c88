//! The Pareto frontier of (error, time) points: the variants nothing else beats on both.

/// One variant as the frontier sees it.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    pub name: String,
    pub error: f64,
    pub time: f64,
}

impl Point {
    pub fn new(name: impl Into<String>, error: f64, time: f64) -> Point {
        Point { name: name.into(), error, time }
    }
}

/// `a` dominates `b`: no worse on either axis and better on at least one.
fn dominates(a: &Point, b: &Point) -> bool {
    a.error <= b.error && a.time <= b.time && (a.error < b.error || a.time < b.time)
}

/// Indices of the Pareto-optimal points (lower error AND lower time), sorted by time, then
/// error, then name. Exact duplicates dominate neither each other, so all of them stay; points
/// with a non-finite coordinate are left out (they cannot be compared).
pub fn frontier_indices(points: &[Point]) -> Vec<usize> {
    let finite = |p: &Point| p.error.is_finite() && p.time.is_finite();
    let mut on: Vec<usize> = (0..points.len())
        .filter(|&i| finite(&points[i]))
        .filter(|&i| !points.iter().any(|q| finite(q) && dominates(q, &points[i])))
        .collect();
    on.sort_by(|&a, &b| {
        let (p, q) = (&points[a], &points[b]);
        p.time.total_cmp(&q.time).then(p.error.total_cmp(&q.error)).then(p.name.cmp(&q.name))
    });
    on
}

/// The Pareto-optimal points themselves, in the order of [`frontier_indices`].
pub fn frontier(points: &[Point]) -> Vec<Point> {
    frontier_indices(points).into_iter().map(|i| points[i].clone()).collect()
}
