//! Saving a session into the text of an existing session file, keeping its comments, key
//! order and layout (`toml_edit`): only the values that changed are rewritten (with the
//! comments around them), keys that the new session adds are appended to their table, keys
//! it drops are removed. The tables are written in a fixed order: the session's tables in the
//! order of the original file (a new one after the table before it in the session), then the
//! optimisation histories (`[[history]]` and their sub-tables) last, in their own order; a
//! comment above a table header or a key moves with it. What is written is always read back
//! with the loader first: nothing is saved that [`Session::parse`] refuses or that reads back
//! as another session.

use crate::fsutil::atomic_write;
use crate::session::{Session, SessionError};
use std::path::Path;
use toml_edit::{ArrayOfTables, DocumentMut, Item, Table, TableLike};

/// The top-level key of the optimisation histories, written after every session table.
const HISTORY: &str = "history";

/// The TOML text of `session` laid out as `original` (the text of a session file): its
/// comments and layout kept, its values updated. When `original` is not a readable session
/// (or the merge would not read back as `session`), the plain serialisation. `Err` when the
/// result is refused by the loader (`origin` names the file in the error).
pub fn text_keeping_layout(
    session: &Session,
    original: Option<&str>,
    origin: &str,
) -> Result<String, SessionError> {
    let plain = session.to_toml()?;
    let merged = original.and_then(|o| merge(o, session));
    for text in merged.iter().chain(std::iter::once(&plain)) {
        match Session::parse(text, origin) {
            Ok(back) if back == *session => return Ok(text.clone()),
            Ok(_) => continue,
            Err(e) => return Err(e),
        }
    }
    Err(SessionError::Invalid {
        line: 0,
        path: origin.to_string(),
        key: "(session)".into(),
        why: "the session does not read back as itself".into(),
    })
}

/// Saves `session` atomically to `path` as [`text_keeping_layout`] lays it out, refreshing the
/// checksums of the profile files it names first (as [`Session::save`]).
pub fn save_keeping_layout(
    session: &mut Session,
    path: &Path,
    original: Option<&str>,
) -> Result<(), SessionError> {
    let base = path.parent().unwrap_or(Path::new(".")).to_path_buf();
    session.refresh_checksums(&base);
    let text = text_keeping_layout(session, original, &path.display().to_string())?;
    atomic_write(path, text.as_bytes()).map_err(|source| SessionError::Io {
        path: path.display().to_string(),
        source,
    })
}

fn value_of(s: &Session) -> Option<toml::Table> {
    toml::Table::try_from(s).ok()
}

/// `original` with the values of `session`; `None` when `original` is not a session.
fn merge(original: &str, session: &Session) -> Option<String> {
    let old = value_of(&Session::parse(original, "").ok()?)?;
    let new = value_of(session)?;
    let mut doc: DocumentMut = original.parse().ok()?;
    update_table(doc.as_table_mut(), &old, &new);
    order_tables(&mut doc);
    Some(doc.to_string())
}

/// Numbers the document's tables (their header positions) in the fixed order: the session's
/// tables by their position in the original file (a table without one, new, right after the
/// table visited before it), then the histories' tables in their array order.
fn order_tables(doc: &mut DocumentMut) {
    let mut keys = Vec::new();
    let mut last = 0;
    visit(doc.as_table(), true, false, &mut |t, history| {
        // The root's keys come before every header.
        last = if keys.is_empty() {
            0
        } else {
            t.position().unwrap_or(last)
        };
        keys.push((history, if history { 0 } else { last }, keys.len()));
    });
    let mut sorted: Vec<usize> = (0..keys.len()).collect();
    sorted.sort_by_key(|&i| keys[i]);
    let mut rank = vec![0; keys.len()];
    for (r, &i) in sorted.iter().enumerate() {
        rank[i] = r;
    }
    let mut n = 0;
    visit_mut(doc.as_table_mut(), &mut |t| {
        t.set_position(rank[n]);
        n += 1;
    });
}

/// Calls `f` on every table with a header under `t` (itself first unless dotted) in the order
/// the document writer visits them, with whether it belongs to the histories (`top`: `t` is
/// the document's root table; `history`: `t` is a history's).
fn visit<'a>(t: &'a Table, top: bool, history: bool, f: &mut dyn FnMut(&'a Table, bool)) {
    if !t.is_dotted() {
        f(t, history);
    }
    for (k, item) in t.iter() {
        let history = history || (top && k == HISTORY);
        match item {
            Item::Table(sub) => visit(sub, false, history, f),
            Item::ArrayOfTables(a) => a.iter().for_each(|sub| visit(sub, false, history, f)),
            _ => {}
        }
    }
}

/// [`visit`] with mutable tables, in the same order.
fn visit_mut(t: &mut Table, f: &mut dyn FnMut(&mut Table)) {
    if !t.is_dotted() {
        f(t);
    }
    for (_, item) in t.iter_mut() {
        match item {
            Item::Table(sub) => visit_mut(sub, f),
            Item::ArrayOfTables(a) => a.iter_mut().for_each(|sub| visit_mut(sub, f)),
            _ => {}
        }
    }
}

/// Brings the document table `doc` (whose session values are `old`) to `new`.
fn update_table(doc: &mut dyn TableLike, old: &toml::Table, new: &toml::Table) {
    let dropped: Vec<String> = doc
        .iter()
        .map(|(k, _)| k.to_string())
        .filter(|k| !new.contains_key(k) && old.contains_key(k))
        .collect();
    for k in dropped {
        doc.remove(&k);
    }
    for (k, nv) in new {
        let ov = old.get(k);
        if ov == Some(nv) {
            continue; // unchanged: written as it was (or left to its default)
        }
        match (doc.get_mut(k), ov, nv) {
            (Some(item), Some(toml::Value::Table(ot)), toml::Value::Table(nt))
                if item.is_table_like() =>
            {
                if let Some(t) = item.as_table_like_mut() {
                    update_table(t, ot, nt);
                }
            }
            (
                Some(Item::ArrayOfTables(a)),
                Some(toml::Value::Array(oa)),
                toml::Value::Array(na),
            ) if tables_only(na) => update_tables(a, oa, na),
            (Some(item), _, _) => replace(item, nv),
            (None, _, _) => {
                if let Some(fresh) = item_of(nv, doc.get(k).is_none()) {
                    doc.insert(k, fresh);
                }
            }
        }
    }
}

/// Whether every element of `a` is a table (an array of tables in the file).
fn tables_only(a: &[toml::Value]) -> bool {
    a.iter().all(toml::Value::is_table)
}

/// Brings the array of tables `doc` (whose values are `old`) to `new` element by element, so
/// that the comments of the tables kept stay with them.
fn update_tables(doc: &mut ArrayOfTables, old: &[toml::Value], new: &[toml::Value]) {
    while doc.len() > new.len() {
        doc.remove(doc.len() - 1);
    }
    for (i, nv) in new.iter().enumerate() {
        let Some(nt) = nv.as_table() else { continue };
        match (doc.get_mut(i), old.get(i).and_then(toml::Value::as_table)) {
            (Some(t), Some(ot)) => update_table(t, ot, nt),
            (Some(t), None) => {
                if let Some(fresh) = table_of(nt) {
                    *t = fresh;
                }
            }
            (None, _) => {
                if let Some(fresh) = table_of(nt) {
                    doc.push(fresh);
                }
            }
        }
    }
}

/// `t` as a document table with its sub-tables, none placed yet (new to the document).
fn table_of(t: &toml::Table) -> Option<Table> {
    match item_of(&toml::Value::Table(t.clone()), true)? {
        Item::Table(t) => Some(t),
        _ => None,
    }
}

/// Replaces `item` by `v`, keeping the comments around it.
fn replace(item: &mut Item, v: &toml::Value) {
    let Some(mut fresh) = item_of(v, !item.is_value()) else {
        return;
    };
    match (&*item, &mut fresh) {
        (Item::Value(old), Item::Value(new)) => *new.decor_mut() = old.decor().clone(),
        (Item::Table(old), Item::Table(new)) => *new.decor_mut() = old.decor().clone(),
        _ => {}
    }
    *item = fresh;
}

/// `v` as a document item: a table or an array of tables as such when `block`, else as a
/// value (inline).
fn item_of(v: &toml::Value, block: bool) -> Option<Item> {
    let mut wrap = toml::Table::new();
    wrap.insert("x".into(), v.clone());
    let text = toml::to_string_pretty(&wrap).ok()?;
    let mut doc: DocumentMut = text.parse().ok()?;
    let item = doc.remove("x")?;
    if block {
        return Some(unplaced(item));
    }
    item.into_value().ok().map(Item::Value)
}

/// `item` with its tables rebuilt without a position: placed in the document after the table
/// before them (their positions were those of the text they were parsed from).
fn unplaced(item: Item) -> Item {
    match item {
        Item::Table(t) => Item::Table(unplaced_table(t)),
        Item::ArrayOfTables(a) => {
            let mut out = ArrayOfTables::new();
            a.into_iter().for_each(|t| out.push(unplaced_table(t)));
            Item::ArrayOfTables(out)
        }
        other => other,
    }
}

fn unplaced_table(t: Table) -> Table {
    let mut out = Table::new();
    out.set_implicit(t.is_implicit());
    out.set_dotted(t.is_dotted());
    *out.decor_mut() = t.decor().clone();
    for (k, v) in t {
        out.insert(&k, unplaced(v));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::NoseSection;
    use crate::session::DEFAULT_TOML;

    fn comments(text: &str) -> Vec<&str> {
        text.lines()
            .filter(|l| l.trim_start().starts_with('#'))
            .collect()
    }

    #[test]
    fn the_default_session_saved_after_an_edit_keeps_every_comment_line() {
        let mut s = Session::default_session();
        if let NoseSection::BSpline { h_mm, .. } = &mut s.crossing.nose {
            *h_mm = 10.5;
        }
        s.track.rail_pad_stiffness_mn_per_m = 321.0;
        s.crossing.wing_raise_mm.ii = Some(1.5);
        let text = text_keeping_layout(&s, Some(DEFAULT_TOML), "t").unwrap();
        assert!(comments(DEFAULT_TOML).len() > 60);
        assert_eq!(comments(&text), comments(DEFAULT_TOML));
        assert_eq!(Session::parse(&text, "t").unwrap(), s);
        assert!(text.contains("h_mm = 10.5"), "{text}");
        // Only the three edited lines (one of them new) differ.
        let before: Vec<&str> = DEFAULT_TOML.lines().collect();
        let changed = text.lines().filter(|l| !before.contains(l)).count();
        assert_eq!(changed, 3, "{text}");
        // The plain serialisation, for comparison, keeps none.
        assert!(comments(&s.to_toml().unwrap()).is_empty());
    }

    #[test]
    fn dropped_keys_go_an_unreadable_original_falls_back_and_bad_sessions_are_refused() {
        let mut s = Session::default_session();
        s.history.push(toml::Table::from_iter([(
            "problem".to_string(),
            toml::Value::String("bspline".into()),
        )]));
        let with = text_keeping_layout(&s, Some(DEFAULT_TOML), "t").unwrap();
        assert!(with.contains("[[history]]"), "{with}");
        let back = Session::default_session();
        let without = text_keeping_layout(&back, Some(&with), "t").unwrap();
        assert!(!without.contains("[[history]]"));
        assert_eq!(comments(&without), comments(DEFAULT_TOML));
        // Not a session: the plain text.
        let plain = text_keeping_layout(&back, Some("not = [toml"), "t").unwrap();
        assert_eq!(plain, back.to_toml().unwrap());
        // The loader's refusal is the save's.
        let mut bad = Session::default_session();
        bad.crossing.flangeway_mm = 200.0;
        let e = text_keeping_layout(&bad, Some(DEFAULT_TOML), "f.toml").unwrap_err();
        assert!(e.to_string().contains("flangeway_mm"), "{e}");
    }

    /// The line numbers of the lines of `text` that start with `start`.
    fn lines_starting(text: &str, start: &str) -> Vec<usize> {
        let lines = text.lines().enumerate();
        lines
            .filter(|(_, l)| l.starts_with(start))
            .map(|(i, _)| i)
            .collect()
    }

    /// The line after the comment `c` in `text`.
    fn after(text: &str, c: &str) -> String {
        let lines: Vec<&str> = text.lines().collect();
        let i = lines
            .iter()
            .position(|l| *l == c)
            .unwrap_or_else(|| panic!("{c}: {text}"));
        lines[i + 1].to_string()
    }

    #[test]
    fn a_save_writes_session_tables_first_histories_last_with_their_comments() {
        // A hand-edited file: two histories between [profiles] and [vehicle], one with a
        // sub-table, each with a comment above its header and one above a key.
        let histories = "# first run: problem II\n[[history]]\nproblem = \"bspline\"\n\
            # the best objective found\nbest_objective = 0.6\n\n\
            [history.settings]\nmax_iterations = 60\n\n\
            # second run\n[[history]]\nproblem = \"semi-ellipse\"\n\n";
        let original = DEFAULT_TOML.replacen("[vehicle]\n", &format!("{histories}[vehicle]\n"), 1);
        let loaded = Session::parse(&original, "t").unwrap();
        assert_eq!(loaded.history.len(), 2);
        // The workbench appends a third history and edits a track value.
        let mut s = loaded.clone();
        s.history.push(toml::Table::from_iter([(
            "problem".to_string(),
            toml::Value::String("robust".into()),
        )]));
        s.track.rail_pad_stiffness_mn_per_m = 321.0;
        let text = text_keeping_layout(&s, Some(&original), "t").unwrap();
        assert_eq!(Session::parse(&text, "t").unwrap(), s, "{text}");
        // Every session table before the first history, the three histories in their order.
        let headers = lines_starting(&text, "[");
        let first_history = lines_starting(&text, "[[history]]")[0];
        let session_headers = headers
            .iter()
            .filter(|&&i| !text.lines().nth(i).unwrap().contains("history"));
        assert!(
            session_headers.clone().all(|&i| i < first_history),
            "{text}"
        );
        assert!(session_headers.count() >= 9, "{text}");
        let problems: Vec<&str> = text
            .lines()
            .filter(|l| l.starts_with("problem = "))
            .collect();
        assert_eq!(
            problems,
            [
                "problem = \"bspline\"",
                "problem = \"semi-ellipse\"",
                "problem = \"robust\""
            ],
            "{text}"
        );
        // Each comment beside its key or header.
        assert_eq!(after(&text, "# first run: problem II"), "[[history]]");
        assert_eq!(
            after(&text, "# the best objective found"),
            "best_objective = 0.6"
        );
        assert_eq!(after(&text, "# second run"), "[[history]]");
        let vehicle =
            "# Paper D/E: Dutch VIRM double-deck intercity coach, static wheel load 89 kN.";
        assert!(text.contains(&format!("[vehicle]\n{vehicle}\n")), "{text}");
        assert_eq!(after(&text, "# file: track data (rail section, sleepers, lateral supports, check rail); empty = the"),
            "# built-in profiles/tracks/ballasted_54e1.toml.");
        // The history's sub-table follows its own history.
        let settings = lines_starting(&text, "[history.settings]")[0];
        let second = lines_starting(&text, "[[history]]")[1];
        assert!(first_history < settings && settings < second, "{text}");
        // Nothing else lost: every comment of the original is kept.
        assert_eq!(comments(&text).len(), comments(&original).len(), "{text}");
        // A save of the saved file changes nothing.
        assert_eq!(text_keeping_layout(&s, Some(&text), "t").unwrap(), text);
    }
}
