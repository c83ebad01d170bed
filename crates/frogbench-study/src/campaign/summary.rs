//! The summary per design of a collected campaign: counts, the spread and worst case of the
//! objective and of every value, the worst constraints and Paper E 6's robust objective.

use super::collect::{csv_error, num, Acc, DesignSummary, Quantity, Robust};
use super::file::Campaign;
use super::results::edge_column;
use crate::optim::{penalised_rsd, RobustSettings};

pub(super) fn summaries(
    c: &Campaign,
    acc: &[Acc],
    value_names: &[String],
    constraint_names: &[String],
) -> Vec<DesignSummary> {
    let per_design = c.case_count();
    let reference_mean = acc
        .first()
        .and_then(|a| a.objective.stat("objective").spread)
        .map(|s| s.mean);
    let settings = RobustSettings::default();
    acc.iter()
        .enumerate()
        .map(|(d, a)| {
            let [error, failed, ok] = a.counts;
            let objective = a.objective.stat("objective");
            let constraints: Vec<(String, f64)> = constraint_names
                .iter()
                .zip(a.constraints.iter().chain(std::iter::repeat(&None)))
                .filter_map(|(n, g)| g.map(|g| (n.clone(), g)))
                .collect();
            let all_ok = ok == per_design && objective.n == per_design;
            let robust = match (all_ok, objective.spread, reference_mean) {
                (true, Some(s), Some(m)) if m != 0.0 => {
                    let g: Vec<f64> = constraints.iter().map(|c| c.1).collect();
                    let (infeasible, rsd_used) = penalised_rsd(s.rsd, &g, &settings);
                    Some(Robust {
                        objective: s.mean / m,
                        rsd_used,
                        g_rsd: rsd_used / settings.rsd_limit,
                        infeasible,
                    })
                }
                _ => None,
            };
            DesignSummary {
                design: d,
                label: c.designs[d].label.clone(),
                runs: per_design,
                ok,
                failed,
                error,
                missing: per_design - ok - failed - error,
                objective,
                robust,
                constraints,
                values: value_names
                    .iter()
                    .enumerate()
                    .map(|(k, n)| match a.values.get(k) {
                        Some(Some(q)) => q.stat(n),
                        _ => Quantity::new().stat(n),
                    })
                    .collect(),
            }
        })
        .collect()
}

pub(super) fn summary_csv_text(
    designs: &[DesignSummary],
    value_names: &[String],
) -> std::io::Result<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let mut head: Vec<String> = [
        "design",
        "label",
        "runs",
        "ok",
        "failed",
        "error",
        "missing",
        "robust_objective",
        "g_rsd",
        "robust_infeasible",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let columns: Vec<(String, f64)> = std::iter::once(("objective".to_string(), 1.0))
        .chain(value_names.iter().map(|n| edge_column(n)))
        .collect();
    for (n, _) in &columns {
        for s in ["mean", "sd", "rsd", "worst"] {
            head.push(format!("{n}_{s}"));
        }
    }
    w.write_record(&head).map_err(csv_error)?;
    for d in designs {
        let mut r = vec![
            d.design.to_string(),
            d.label.clone(),
            d.runs.to_string(),
            d.ok.to_string(),
            d.failed.to_string(),
            d.error.to_string(),
            d.missing.to_string(),
            num(d.robust.as_ref().map(|r| r.objective)),
            num(d.robust.as_ref().map(|r| r.g_rsd)),
            d.robust
                .as_ref()
                .map_or(String::new(), |r| r.infeasible.to_string()),
        ];
        for (s, (_, k)) in std::iter::once(&d.objective).chain(&d.values).zip(&columns) {
            let sp = s.spread;
            r.push(num(sp.map(|s| s.mean * k)));
            r.push(num(sp.map(|s| s.std_dev * k)));
            r.push(num(sp.map(|s| s.rsd)));
            r.push(num(s.worst.map(|w| w * k)));
        }
        w.write_record(&r).map_err(csv_error)?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| std::io::Error::other(e.to_string()))?;
    Ok(String::from_utf8_lossy(&bytes).into_owned())
}
