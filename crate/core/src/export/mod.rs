//! Writers that take a model or an analysis to other tools: model JSON (notebooks, the page),
//! CSV (spreadsheets), BVH (Blender and other animation tools).
//!
//! Each writer lives in its own file and depends only on the stages upstream of it.

pub mod bvh;
pub mod csv;
pub mod json;
