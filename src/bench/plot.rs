//! The bench's plot: error against GPU time as SVG, with its axes, ticks and frontier.

use std::fmt::Write as _;

use super::report::{db, esc, interval_ms};
use super::{Report, VariantResult};

/// A round step of about `range / 5`: 1, 2, 2.5 or 5 times a power of ten.
fn nice_step(range: f64) -> f64 {
    let raw = if range > 0.0 && range.is_finite() { range / 5.0 } else { 1.0 };
    let p = 10f64.powf(raw.log10().floor());
    let m = raw / p;
    p * if m <= 1.0 {
        1.0
    } else if m <= 2.0 {
        2.0
    } else if m <= 2.5 {
        2.5
    } else if m <= 5.0 {
        5.0
    } else {
        10.0
    }
}

fn tick_label(v: f64, step: f64) -> String {
    let decimals = (-step.log10().floor()).max(0.0) as usize
        + usize::from((step / 10f64.powf(step.log10().floor()) - 2.5).abs() < 1e-9);
    format!("{v:.decimals$}")
}

/// Log-scale ticks: 1, 2 and 5 times the powers of ten inside [lo, hi].
fn log_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let mut ticks = Vec::new();
    let mut p = 10f64.powf(lo.log10().floor());
    while p <= hi * 1.000_001 {
        for m in [1.0, 2.0, 5.0] {
            let t = p * m;
            if t >= lo * 0.999_999 && t <= hi * 1.000_001 {
                ticks.push(t);
            }
        }
        p *= 10.0;
    }
    ticks
}

/// The nearest of 1, 2, 5 times a power of ten below (or above) `v`.
fn round_125(v: f64, up: bool) -> f64 {
    let p = 10f64.powf(v.log10().floor());
    let steps = [1.0, 2.0, 5.0, 10.0];
    if up {
        p * steps.into_iter().find(|&m| p * m >= v * 0.999_999).unwrap_or(10.0)
    } else {
        p * steps.into_iter().rev().find(|&m| p * m <= v * 1.000_001).unwrap_or(1.0)
    }
}

fn log_tick_label(t: f64) -> String {
    if t >= 1.0 {
        format!("{t:.0}")
    } else {
        let decimals = (-t.log10().floor()) as usize;
        format!("{t:.decimals$}")
    }
}

/// The error-vs-time scatter: every variant a point (name and figures on hover), the Pareto
/// frontier a line with its points named. Time is on a log axis (variants differ by orders of
/// magnitude); the error axis spans the data, not zero. `standalone` adds the XML header.
pub fn svg_plot(report: &Report, standalone: bool) -> String {
    let (w, h) = (780.0, 470.0);
    let (left, right, top, bottom) = (72.0, 190.0, 34.0, 58.0);
    let (pw, ph) = (w - left - right, h - top - bottom);
    let pts: Vec<(f64, f64, &VariantResult)> = report
        .variants
        .iter()
        .filter(|v| v.error.rmse.is_finite())
        .map(|v| ((v.time.ao.median_ns as f64 / 1e6).max(1e-6), v.error.rmse, v))
        .collect();
    let fold = |f: fn(&(f64, f64, &VariantResult)) -> f64, init: f64, pick: fn(f64, f64) -> f64| {
        pts.iter().map(f).fold(init, pick)
    };
    let (t_lo, t_hi) = (fold(|p| p.0, f64::INFINITY, f64::min), fold(|p| p.0, 0.0, f64::max));
    let (e_lo, e_hi) = (fold(|p| p.1, f64::INFINITY, f64::min), fold(|p| p.1, 0.0, f64::max));
    let (t_lo, t_hi) = if pts.is_empty() { (0.1, 10.0) } else { (t_lo, t_hi) };
    let (e_lo, e_hi) = if pts.is_empty() { (0.0, 1.0) } else { (e_lo, e_hi) };
    // A 1-2-5 aligned time range with some room on both sides.
    let (x_lo, x_hi) = (round_125(t_lo / 1.3, false), round_125(t_hi * 1.3, true));
    let ys = nice_step((e_hi - e_lo).max(e_hi * 0.05).max(1e-6));
    let y_lo = ((e_lo - ys * 0.5) / ys).floor().max(0.0) * ys;
    let y_hi = ((e_hi + ys * 0.5) / ys).ceil() * ys;
    let x = |t: f64| left + (t.log10() - x_lo.log10()) / (x_hi.log10() - x_lo.log10()) * pw;
    let y = |e: f64| top + ph - (e - y_lo) / (y_hi - y_lo) * ph;
    let mut s = String::new();
    if standalone {
        s.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    }
    let _ = writeln!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" \
         font-family=\"Helvetica, Arial, sans-serif\" font-size=\"12\">"
    );
    let _ = writeln!(s, "<rect width=\"{w}\" height=\"{h}\" fill=\"white\"/>");
    let _ = writeln!(
        s,
        "<text x=\"{left}\" y=\"20\" font-size=\"14\" font-weight=\"bold\">{}: error vs time, {}x{}</text>",
        esc(&report.scene),
        report.width,
        report.height
    );
    for t in log_ticks(x_lo, x_hi) {
        let _ = writeln!(
            s,
            "<line x1=\"{0:.1}\" y1=\"{top}\" x2=\"{0:.1}\" y2=\"{1}\" stroke=\"#e6e6e6\"/>",
            x(t),
            top + ph
        );
        let _ = writeln!(
            s,
            "<text x=\"{:.1}\" y=\"{}\" text-anchor=\"middle\">{}</text>",
            x(t),
            top + ph + 16.0,
            log_tick_label(t)
        );
    }
    let mut e = y_lo;
    while e <= y_hi + ys * 1e-9 {
        let _ = writeln!(
            s,
            "<line x1=\"{left}\" y1=\"{0:.1}\" x2=\"{1}\" y2=\"{0:.1}\" stroke=\"#e6e6e6\"/>",
            y(e),
            left + pw
        );
        let _ = writeln!(
            s,
            "<text x=\"{}\" y=\"{:.1}\" text-anchor=\"end\">{}</text>",
            left - 6.0,
            y(e) + 4.0,
            tick_label(e, ys)
        );
        e += ys;
    }
    let _ =
        writeln!(s, "<rect x=\"{left}\" y=\"{top}\" width=\"{pw}\" height=\"{ph}\" fill=\"none\" stroke=\"#888\"/>");
    let _ = writeln!(
        s,
        "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">AO passes median time, ms, log scale; bars: interval ({}; relative only on a CPU driver)</text>",
        left + pw / 2.0,
        h - 14.0,
        esc(&report.timing_source)
    );
    let _ = writeln!(
        s,
        "<text transform=\"translate(18 {}) rotate(-90)\" text-anchor=\"middle\">RMSE vs ray-traced reference (after blur)</text>",
        top + ph / 2.0
    );
    let mut frontier: Vec<&(f64, f64, &VariantResult)> = pts.iter().filter(|p| p.2.on_frontier).collect();
    frontier.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    if frontier.len() > 1 {
        let line: Vec<String> = frontier.iter().map(|p| format!("{:.1},{:.1}", x(p.0), y(p.1))).collect();
        let _ = writeln!(
            s,
            "<polyline points=\"{}\" fill=\"none\" stroke=\"#d9480f\" stroke-width=\"1.5\"/>",
            line.join(" ")
        );
    }
    for (t, e, v) in pts.iter().filter(|p| !p.2.on_frontier).chain(frontier.iter().copied()) {
        let (fill, r) = if v.on_frontier { ("#d9480f", 5.0) } else { ("#7f9cc6", 4.0) };
        // The AO time's interval as a bar through the point.
        let (lo, hi) = (v.time.ao.lo_ns as f64 / 1e6, v.time.ao.hi_ns as f64 / 1e6);
        if hi > lo && lo > 0.0 {
            let _ = writeln!(
                s,
                "<line x1=\"{0:.1}\" y1=\"{1:.1}\" x2=\"{2:.1}\" y2=\"{1:.1}\" stroke=\"{fill}\" stroke-width=\"1.5\"/>",
                x(lo),
                y(*e),
                x(hi)
            );
        }
        let _ = writeln!(
            s,
            "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"{r}\" fill=\"{fill}\" fill-opacity=\"0.85\"><title>{} - RMSE {:.4}, PSNR {} dB, {} ms{}</title></circle>",
            x(*t),
            y(*e),
            esc(&v.name),
            e,
            db(v.error.psnr_db),
            interval_ms(&v.time.ao),
            if v.on_frontier { " (Pareto frontier)" } else { "" }
        );
    }
    // Frontier names beside their points, nudged down until they overlap no earlier name.
    let mut placed: Vec<(f64, f64, f64)> = Vec::new();
    for (t, e, v) in &frontier {
        let (lx, width) = (x(*t) + 7.0, 6.5 * v.name.chars().count() as f64);
        let mut ly = y(*e) - 6.0;
        for _ in 0..20 {
            let hit = placed.iter().any(|&(px, py, pw)| lx < px + pw && px < lx + width && (ly - py).abs() < 13.0);
            if !hit {
                break;
            }
            ly += 13.0;
        }
        placed.push((lx, ly, width));
        let _ = writeln!(s, "<text x=\"{lx:.1}\" y=\"{ly:.1}\" fill=\"#a33a0c\">{}</text>", esc(&v.name));
    }
    let lx = left + pw + 14.0;
    let _ = writeln!(
        s,
        "<circle cx=\"{lx}\" cy=\"{}\" r=\"5\" fill=\"#d9480f\"/><text x=\"{}\" y=\"{}\">Pareto frontier</text>",
        top + 10.0,
        lx + 10.0,
        top + 14.0
    );
    let _ = writeln!(
        s,
        "<circle cx=\"{lx}\" cy=\"{}\" r=\"4\" fill=\"#7f9cc6\"/><text x=\"{}\" y=\"{}\">other variants</text>",
        top + 28.0,
        lx + 10.0,
        top + 32.0
    );
    let _ =
        writeln!(s, "<text x=\"{lx}\" y=\"{}\" font-size=\"11\" fill=\"#555\">lower-left is better</text>", top + 52.0);
    let _ = writeln!(
        s,
        "<text x=\"{lx}\" y=\"{}\" font-size=\"11\" fill=\"#555\">reference: {} spp</text>",
        top + 68.0,
        report.spp
    );
    let _ = writeln!(
        s,
        "<text x=\"{lx}\" y=\"{}\" font-size=\"11\" fill=\"#555\">hover a point for its name</text>",
        top + 84.0
    );
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nice_steps_are_round() {
        assert_eq!(nice_step(10.0), 2.0);
        assert_eq!(nice_step(0.12), 0.025);
        assert_eq!(nice_step(4.0), 1.0);
        assert_eq!(nice_step(0.0), 1.0);
    }

    #[test]
    fn log_ticks_are_1_2_5() {
        assert_eq!(log_ticks(1.0, 100.0), vec![1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0]);
        assert_eq!(log_tick_label(0.05), "0.05");
        assert_eq!(log_tick_label(200.0), "200");
        assert_eq!((round_125(140.0, false), round_125(11_000.0, true)), (100.0, 20_000.0));
        assert_eq!((round_125(0.3, false), round_125(0.3, true)), (0.2, 0.5));
    }
}
