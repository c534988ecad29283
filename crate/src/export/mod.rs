//! Writers that take a model or an analysis to other tools: model JSON (notebooks, the page),
//! CSV (spreadsheets).
//!
//! Each writer lives in its own file and depends only on the stages upstream of it.

pub mod csv;
pub mod json;
