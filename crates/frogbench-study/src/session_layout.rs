//! Saving a session into the text of an existing session file, keeping its comments, key
//! order and layout (`toml_edit`): only the values that changed are rewritten (with the
//! comments around them), keys that the new session adds are appended to their table, keys
//! it drops are removed. What is written is always read back with the loader first: nothing
//! is saved that [`Session::parse`] refuses or that reads back as another session.

use crate::fsutil::atomic_write;
use crate::session::{Session, SessionError};
use std::path::Path;
use toml_edit::{DocumentMut, Item, TableLike};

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
    Some(doc.to_string())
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
            (Some(item), _, _) => replace(item, nv),
            (None, _, _) => {
                if let Some(fresh) = item_of(nv, doc.get(k).is_none()) {
                    doc.insert(k, fresh);
                }
            }
        }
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
        return Some(item);
    }
    item.into_value().ok().map(Item::Value)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::NoseSection;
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
}
