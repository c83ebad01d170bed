//! The newest speed table of docs/simulation.md section 5 (`frogbench bench --markdown`) is
//! of the current defaults: its steps per configuration are those the default session's
//! passages take now. A change of a default that changes the passages (steps, zone, range)
//! fails this test until the table is measured again; the timings themselves are not
//! asserted (speed is for benches, not tests).

mod common;
use common::json;

/// The rows `(configuration, steps, fine steps)` of the first table in section 5 of
/// `docs` with a `steps (fine)` column.
fn newest_speed_rows(docs: &str) -> Vec<(String, u64, u64)> {
    let section = docs
        .split("\n## 5. Speed")
        .nth(1)
        .and_then(|s| s.split("\n## 6.").next())
        .expect("docs/simulation.md has a section 5, Speed");
    let mut lines = section
        .lines()
        .skip_while(|l| !l.contains("| steps (fine) |"));
    let header: Vec<&str> = lines
        .next()
        .expect("a speed table in section 5")
        .split('|')
        .map(str::trim)
        .collect();
    let col = header
        .iter()
        .position(|c| *c == "steps (fine)")
        .expect("the steps column");
    lines
        .skip(1)
        .take_while(|l| l.starts_with('|'))
        .map(|l| {
            let cells: Vec<&str> = l.split('|').map(str::trim).collect();
            let (steps, fine) = cells[col]
                .trim_end_matches(')')
                .split_once(" (")
                .unwrap_or_else(|| panic!("steps (fine) in {l:?}"));
            (
                cells[1].to_string(),
                steps.parse().expect("steps"),
                fine.parse().expect("fine steps"),
            )
        })
        .collect()
}

#[test]
fn the_newest_speed_table_is_of_the_current_defaults() {
    let docs = include_str!("../docs/simulation.md");
    let rows = newest_speed_rows(docs);
    assert_eq!(rows.len(), 3, "wheelset, bogie and vehicle: {rows:?}");
    let v = json(&["bench", "--json", "--runs", "1"]);
    for (model, steps, fine) in rows {
        let now = (
            v[&model]["steps"].as_u64().unwrap(),
            v[&model]["fine_steps"].as_u64().unwrap(),
        );
        assert_eq!(
            (steps, fine),
            now,
            "docs/simulation.md 5: the newest speed table gives {model} {steps} ({fine}) \
             steps, the defaults take {} ({}): measure again and paste \
             `frogbench bench --markdown` there",
            now.0,
            now.1
        );
    }
}

#[test]
fn the_table_reader_finds_the_first_steps_table_of_section_5() {
    let docs = "## 4. x\n| a | steps (fine) |\n|---|---|\n| no | 1 (1) |\n\
                ## 5. Speed\ntext\n| configuration | steps (fine) |\n|---|---|\n\
                | wheelset | 6751 (1288) |\n| bogie | 10 (2) |\n\ntext\n\
                | configuration | steps (fine) |\n|---|---|\n| old | 5 (5) |\n## 6. y\n";
    assert_eq!(
        newest_speed_rows(docs),
        vec![
            ("wheelset".to_string(), 6751, 1288),
            ("bogie".to_string(), 10, 2)
        ]
    );
}
