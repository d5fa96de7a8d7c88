//! `snapshot test`'s report: report.html (expected, actual and difference side by side for each
//! failing case, its metrics and choices, and the failures counted per choice, so that a
//! regression that follows one choice stands out) and junit.xml for CI systems.

use std::collections::BTreeMap;
use std::fmt::Write;
use std::path::Path;

use super::{CaseResult, Status, Suite, Summary, IMAGES};
use crate::bench::report::esc;
use crate::error::Result;

pub fn write(suite: &Suite, summary: &Summary, dir: &Path) -> Result<()> {
    let file = |name: &str, text: String| crate::emit::OutputFile::new(name.to_owned(), text.into_bytes());
    let files = [file("report.html", html(suite, summary)?), file("junit.xml", junit(suite, summary))];
    crate::emit::write_folder(dir, &files)?;
    Ok(())
}

/// A PNG file as a data URI (the report stands alone).
fn image(path: &Path) -> Option<String> {
    use base64::Engine;
    let bytes = std::fs::read(path).ok()?;
    Some(format!("data:image/png;base64,{}", base64::engine::general_purpose::STANDARD.encode(bytes)))
}

fn html(suite: &Suite, summary: &Summary) -> Result<String> {
    let mut s = String::new();
    let failed: Vec<&CaseResult> = summary.failed().collect();
    let _ = write!(
        s,
        "<!doctype html><meta charset=\"utf-8\"><title>ssaogen snapshots</title>\
         <style>body{{font:14px sans-serif;margin:2em}}td,th{{padding:2px 8px;text-align:left}}\
         img{{image-rendering:pixelated;width:192px;margin-right:6px}}.changed{{color:#b00}}.new{{color:#06c}}</style>\
         <h1>ssaogen snapshot test: {}</h1><p>{} cases, {} passed, {} changed, {} new, {:.1} s. \
         Pending results are beside their goldens under <code>{}</code>: \
         <code>ssaogen snapshot review</code>, or <code>snapshot accept CASE</code> / <code>reject CASE</code>.</p>",
        esc(&suite.path.display().to_string()),
        summary.results.len(),
        summary.results.iter().filter(|r| r.status == Status::Passed).count(),
        failed.iter().filter(|r| r.status == Status::Changed).count(),
        failed.iter().filter(|r| r.status == Status::New).count(),
        summary.seconds,
        esc(&suite.goldens.display().to_string()),
    );
    // Failures per choice value against cases with that value.
    let mut per_choice: BTreeMap<(String, String), (usize, usize)> = BTreeMap::new();
    for r in &summary.results {
        for (k, v) in &r.choices {
            let e = per_choice.entry((k.clone(), v.clone())).or_default();
            e.1 += 1;
            if r.status == Status::Changed {
                e.0 += 1;
            }
        }
    }
    s.push_str("<h2>Changed cases by choice</h2><table><tr><th>choice</th><th>value</th><th>changed / cases</th></tr>");
    for ((k, v), (bad, all)) in per_choice.iter().filter(|(_, (bad, _))| *bad > 0) {
        let _ = write!(s, "<tr><td>{}</td><td>{}</td><td>{bad} / {all}</td></tr>", esc(k), esc(v));
    }
    s.push_str("</table>");
    s.push_str("<h2>Failing cases</h2>");
    for r in &failed {
        let dir = suite.goldens.join(&r.id);
        let class = if r.status == Status::New { "new" } else { "changed" };
        let _ = write!(s, "<h3 class=\"{class}\">{} ({class})</h3><p>", esc(&r.id));
        for b in &r.breaks {
            let _ = write!(s, "{}<br>", esc(b));
        }
        let choices: Vec<String> = r.choices.iter().map(|(k, v)| format!("{k} {v}")).collect();
        let _ = write!(s, "choices: {}</p>", esc(&choices.join(", ")));
        for (name, _) in IMAGES {
            let _ = write!(s, "<p>{name}: ");
            for (label, file) in [
                ("expected", format!("{name}.png")),
                ("actual", format!("{name}.new.png")),
                ("difference x16", format!("{name}.diff.png")),
            ] {
                if let Some(uri) = image(&dir.join(&file)) {
                    let _ = write!(s, "<img src=\"{uri}\" title=\"{label}\" alt=\"{label}\">");
                }
            }
            if let Some(m) = r.metrics.get(name) {
                let _ = write!(
                    s,
                    " max {:.3e}, mean {:.3e}, over {:.2}%, FLIP {:.4}",
                    m.max_abs,
                    m.mean_abs,
                    m.over_fraction * 100.0,
                    m.flip_mean
                );
            }
            s.push_str("</p>");
        }
    }
    Ok(s)
}

fn xml(s: &str) -> String {
    esc(s).replace('\'', "&apos;")
}

fn junit(suite: &Suite, summary: &Summary) -> String {
    let failures = summary.failed().count();
    let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        s,
        "<testsuite name=\"ssaogen snapshots {}\" tests=\"{}\" failures=\"{failures}\" errors=\"0\" time=\"{:.3}\">",
        xml(&suite.path.display().to_string()),
        summary.results.len(),
        summary.seconds
    );
    for r in &summary.results {
        let (class, name) = r.id.split_once('/').unwrap_or(("", &r.id));
        let _ = write!(s, "  <testcase classname=\"{}\" name=\"{}\" time=\"{:.3}\"", xml(class), xml(name), r.seconds);
        match r.status {
            Status::Passed => s.push_str("/>\n"),
            Status::New => s.push_str(">\n    <failure message=\"new: no golden yet\" type=\"new\"/>\n  </testcase>\n"),
            Status::Changed => {
                let _ = write!(
                    s,
                    ">\n    <failure message=\"{}\" type=\"changed\"/>\n  </testcase>\n",
                    xml(&r.breaks.join("; "))
                );
            }
        }
    }
    s.push_str("</testsuite>\n");
    s
}
