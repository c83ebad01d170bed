use super::*;

const XY: Table = Table::with_header(&["x_mm", "v_mm"], 2, 2);

const PADS: Table = Table::with_header(&["x_m", "k", "usp"], 2, 1);

const LOOSE: Table = Table::loose(&["x_m", "value_mm"], 2);

fn xy(text: &str) -> Result<Vec<Row<(f64, f64)>>, CsvError> {
    parse(text, "t.csv", &XY)
}

#[test]
fn a_good_file_with_comments_and_blank_lines() {
    let rows = xy("# measured\n\nx_mm, v_mm # header\n0,23\n\n# gap\n120, 10 # last\n").unwrap();
    let got: Vec<(usize, (f64, f64))> = rows.iter().map(|r| (r.line, r.value)).collect();
    assert_eq!(got, vec![(4, (0.0, 23.0)), (7, (120.0, 10.0))]);
    let rows: Vec<Row<(f64, f64)>> = parse("-1.0 0\n0.0;\t-2.5\n\n1,0\n", "m.txt", &LOOSE).unwrap();
    let got: Vec<(usize, (f64, f64))> = rows.iter().map(|r| (r.line, r.value)).collect();
    assert_eq!(
        got,
        vec![(1, (-1.0, 0.0)), (2, (0.0, -2.5)), (4, (1.0, 0.0))]
    );
}

#[test]
fn optional_columns_are_none_when_absent_or_empty() {
    let rows: Vec<Row<(f64, f64, Option<f64>)>> =
        parse("x_m,k,usp\n0.3,65\n0.9,65,\n1.5,65,2\n", "p.csv", &PADS).unwrap();
    let v: Vec<_> = rows.iter().map(|r| r.value).collect();
    assert_eq!(
        v,
        vec![(0.3, 65.0, None), (0.9, 65.0, None), (1.5, 65.0, Some(2.0))]
    );
    // The header may leave the optional column out, not name another one.
    assert!(parse::<(f64, f64, Option<f64>)>("x_m,k\n0.3,65\n", "p.csv", &PADS).is_ok());
    let e = parse::<(f64, f64, Option<f64>)>("x,k\n0.3,65\n", "p.csv", &PADS).unwrap_err();
    assert_eq!(
        e.to_string(),
        "p.csv:1: expected the header `x_m,k[,usp]`, found a line of 2 fields that is not it \
         (the line is not shown)"
    );
}

#[test]
fn a_bad_number_names_the_file_line_and_column() {
    let e = xy("x_mm,v_mm\n0,23\n120,abc\n").unwrap_err();
    assert_eq!(
        e.to_string(),
        "t.csv:3: column v_mm: expected a number (the field is not shown)"
    );
    let e = xy("x_mm,v_mm\n0,inf\n1,2\n").unwrap_err();
    assert_eq!(
        e.to_string(),
        "t.csv:2: column v_mm: expected a finite number, found NaN or infinity"
    );
    let e = parse::<(f64, f64)>("1 2\n# c\n3 x4\n", "m.txt", &LOOSE).unwrap_err();
    assert_eq!(
        (e.line, e.why.as_str()),
        (
            3,
            "column value_mm: expected a number (the field is not shown)"
        )
    );
}

#[test]
fn short_and_long_rows_and_too_few_rows() {
    let e = xy("x_mm,v_mm\n0,23\n120\n").unwrap_err();
    assert_eq!(
        e.to_string(),
        "t.csv:3: expected 2 columns (x_mm,v_mm), found 1"
    );
    let e = xy("x_mm,v_mm\n0,23,4\n").unwrap_err();
    assert_eq!(e.line, 2);
    let e = parse::<(f64, f64, Option<f64>)>("x_m,k\n,65\n", "p.csv", &PADS).unwrap_err();
    assert_eq!(e.to_string(), "p.csv:2: x_m is missing");
    let e = xy("x_mm,v_mm\n0,23\n").unwrap_err();
    assert_eq!(
        e.to_string(),
        "t.csv:2: expected at least 2 data rows, found 1"
    );
    let e = read::<(f64, f64)>(Path::new("/nonexistent/t.csv"), &XY).unwrap_err();
    assert!(e.to_string().starts_with("/nonexistent/t.csv:0: "), "{e}");
}
