//! examples/covariance/README.md quotes the validation table the committed
//! script wrote (examples/covariance/out/validation.md, from
//! `cargo run --release --example covariance_validation -- --mc-csv
//! examples/covariance/out/mc_stats.csv --cases a,b,c,d`), line for line, and
//! every row's figures give its verdict: |cov/MC − 1| against
//! max(10 %, 3 SE/σ), both recomputed from the printed σ, SE and run count.

use std::path::Path;

fn read(rel: &str) -> String {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join(rel);
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// The numbers of a table cell: "0.1614 ± 0.0067 (300)" → [0.1614, 0.0067, 300].
fn numbers(cell: &str) -> Vec<f64> {
    cell.split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-' || c == '+'))
        .filter(|s| !s.is_empty() && *s != "-" && *s != "+")
        .map(|s| s.parse().unwrap_or_else(|e| panic!("{cell}: {s}: {e}")))
        .collect()
}

#[test]
fn the_readme_quotes_the_validation_table_and_its_verdicts_hold() {
    let out = read("examples/covariance/out/validation.md");
    let readme = read("examples/covariance/README.md");
    let mut rows = 0;
    let mut outside = 0;
    for line in out.lines() {
        if line.starts_with("| ")
            || line.starts_with("- `")
            || line.starts_with("Outside the tolerance")
        {
            assert!(
                readme.lines().any(|l| l == line),
                "README does not quote: {line}"
            );
        }
        if !line.starts_with("| ") || line.starts_with("| case") {
            continue;
        }
        let c: Vec<&str> = line.trim_matches('|').split('|').map(str::trim).collect();
        assert_eq!(c.len(), 8, "{line}");
        let cov: f64 = c[3].parse().unwrap();
        let mc = numbers(c[4]);
        assert_eq!(mc.len(), 3, "{line}");
        let (sigma, se, runs) = (mc[0], mc[1], mc[2]);
        assert!(runs >= 300.0, "{line}: fewer than 300 seeds");
        let rel = numbers(c[5])[0] / 100.0;
        let tol = numbers(c[6])[0] / 100.0;
        // The printed figures are rounded: 4 decimals, 0.1 %.
        assert!(
            (cov / sigma - 1.0 - rel).abs() < 1.5e-3 + 1e-4 / sigma,
            "{line}"
        );
        assert!(
            (tol - 0.10f64.max(3.0 * se / sigma)).abs() < 1.5e-3 + 3e-4 / sigma,
            "{line}"
        );
        let within = rel.abs() <= tol;
        assert_eq!(c[7], if within { "yes" } else { "no" }, "{line}");
        outside += usize::from(!within);
        rows += 1;
    }
    // (a) 2 methods, (b) 2, (c) 3, (d) 2, (e) 2; 7 figures each.
    assert_eq!(rows, 7 * 11, "rows of the table");
    let summary = format!("Outside the tolerance: {outside} of {rows}.");
    assert!(out.contains(&summary), "{summary}");
    for case in [
        "a_gauss_markov",
        "b_wuhan_kaifeng",
        "c_methods",
        "d_references",
    ] {
        assert!(out.contains(&format!("| {case} |")), "{case}");
    }
}
