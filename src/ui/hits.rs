//! The hit-map of a frame: the rectangles of the frame's tabs and table rows with the action
//! a left click on each gives. The views record their rows while they draw
//! ([`rows`]); only [`super::draw_mapped`] collects them (a plain [`super::draw`] records
//! nothing), so that the `tui` maps a click through the layout of the frame on screen.

use crate::app::views::Rows;
use crate::app::{Action, View};
use ratatui::layout::{Position, Rect};
use std::cell::RefCell;

/// The clickable rectangles of one frame, in drawing order (a later one is on top).
#[derive(Debug, Clone, Default)]
pub struct HitMap {
    /// Each rectangle and the action of a click in it.
    pub areas: Vec<(Rect, Action)>,
}

impl HitMap {
    /// The action of a left click at column `x`, row `y` (the topmost rectangle there).
    pub fn click(&self, x: u16, y: u16) -> Option<Action> {
        self.areas
            .iter()
            .rev()
            .find(|(r, _)| r.contains(Position { x, y }))
            .map(|(_, a)| a.clone())
    }
}

thread_local! {
    /// The map being recorded by the frame drawn now on this thread (`None`: not recording).
    static RECORDING: RefCell<Option<HitMap>> = const { RefCell::new(None) };
}

/// Starts recording the hits of a frame.
pub(super) fn begin() {
    RECORDING.with(|r| *r.borrow_mut() = Some(HitMap::default()));
}

/// Ends the recording and gives the frame's map.
pub(super) fn take() -> HitMap {
    RECORDING
        .with(|r| r.borrow_mut().take())
        .unwrap_or_default()
}

/// Records one clickable rectangle (nothing when not recording).
pub(super) fn area(r: Rect, action: Action) {
    RECORDING.with(|rec| {
        if let Some(m) = rec.borrow_mut().as_mut() {
            m.areas.push((r, action));
        }
    });
}

/// Records the visible rows of a bordered table drawn in `table` with `header` header rows,
/// scrolled to `offset`, whose rows are `heights` tall: row `i` gives `action(i)`.
pub(super) fn rows(
    table: Rect,
    header: u16,
    offset: usize,
    heights: &[u16],
    action: impl Fn(usize) -> Action,
) {
    let inner = Rect {
        x: table.x + 1,
        y: table.y + 1,
        width: table.width.saturating_sub(2),
        height: table.height.saturating_sub(2),
    };
    let bottom = inner.y + inner.height;
    let mut y = inner.y + header.min(inner.height);
    for (i, &h) in heights.iter().enumerate().skip(offset) {
        if y >= bottom {
            break;
        }
        let h = h.max(1).min(bottom - y);
        area(
            Rect {
                y,
                height: h,
                ..inner
            },
            action(i),
        );
        y += h;
    }
}

/// Records the rows of a bordered table of [`crate::app::App::targets`] drawn in `view`:
/// `n` one-line rows after `header` header rows, scrolled to `offset`, its row 0 being target
/// `first`.
pub(super) fn targets(table: Rect, header: u16, offset: usize, n: usize, first: usize, view: View) {
    rows(table, header, offset, &vec![1; n], |i| Action::SelectRow {
        view,
        rows: Rows::Targets,
        row: first + i,
    });
}

/// Records the rows of the optimisation view's history table (one header row; row heights
/// `heights`, scrolled to `offset`).
pub(super) fn histories(table: Rect, offset: usize, heights: &[u16]) {
    rows(table, 1, offset, heights, |row| Action::SelectRow {
        view: View::Optimisation,
        rows: Rows::Histories,
        row,
    });
}

/// Records the rows of the optimisation view's iteration table (one header row, `n` one-line
/// rows, scrolled to `offset`).
pub(super) fn iterations(table: Rect, offset: usize, n: usize) {
    rows(table, 1, offset, &vec![1; n], |row| Action::SelectRow {
        view: View::Optimisation,
        rows: Rows::Iterations,
        row,
    });
}
