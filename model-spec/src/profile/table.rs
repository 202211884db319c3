//! The text of a profile: a header row, then one row of numbers per station, converted to SI.
//! Commas separate cells; blank lines and lines starting with `#` (a rig's notes) are skipped.

use super::columns::{Column, columns};
use super::profile_error;
use crate::{SpecError, without_byte_order_mark};
use std::path::Path;

/// The columns and the rows, in SI.
pub(super) struct Table {
    /// 1-based line of the header.
    pub header_line: usize,
    /// The columns, in file order.
    pub columns: Vec<Column>,
    /// The rows, in file order.
    pub rows: Vec<Row>,
}

/// One station's values.
pub(super) struct Row {
    /// 1-based line in the file.
    pub line: usize,
    /// One value per column, in SI.
    pub values: Vec<f64>,
}

/// Reads the header and the rows; every cell a finite number.
pub(super) fn read(text: &str, file: &Path) -> Result<Table, SpecError> {
    let mut lines = without_byte_order_mark(text)
        .lines()
        .enumerate()
        .map(|(i, line)| (i + 1, line))
        .filter(|(_, line)| !line.trim().is_empty() && !line.trim_start().starts_with('#'));
    let Some((header_line, header)) = lines.next() else {
        return Err(profile_error(file, 1, "", "no header row: the file is empty".to_owned()));
    };
    let columns = columns(&header.split(',').collect::<Vec<_>>(), file, header_line)?;
    let mut rows = Vec::new();
    for (line, text) in lines {
        let cells: Vec<&str> = text.split(',').collect();
        if cells.len() != columns.len() {
            let column = columns.get(cells.len()).or(columns.last()).map_or("", |c| &c.header);
            return Err(profile_error(
                file,
                line,
                column,
                format!("{} cells, but the header names {} columns", cells.len(), columns.len()),
            ));
        }
        let mut values = Vec::with_capacity(cells.len());
        for (cell, column) in cells.iter().zip(&columns) {
            let cell = cell.trim();
            let value = cell.parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| {
                let what = if cell.is_empty() { "empty".to_owned() } else { format!("`{cell}`") };
                profile_error(file, line, &column.header, format!("{what} is not a finite number"))
            })?;
            values.push(value * column.factor);
        }
        rows.push(Row { line, values });
    }
    Ok(Table { header_line, columns, rows })
}
