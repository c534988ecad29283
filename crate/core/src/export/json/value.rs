//! The JSON grammar the model document needs (RFC 8259): a reader into a tree that keeps each
//! value's place in the text ([`reader`]), the typed reads with serde's wording of what went
//! wrong ([`typed`]), and trees built to be written, which serde_json's serializer writes.
//!
//! The reader replaced serde_json's deserializer in the wasm module (issue 16, target 3;
//! BENCHMARKS.md, run 10): serde_json, its exact float parser and the deserialising code serde
//! generated for the document were 51 KB of the module gzipped, the reader is a fraction of
//! that. It reads what serde_json reads, with serde_json's messages and positions: numbers
//! exactly, by the standard library's correctly rounded parser (serde_json's `float_roundtrip`
//! gave the same numbers), integers kept as integers as serde_json keeps them; the tests below
//! compare the two. Writing is serde_json's own ([`write()`]): its serializer ships in the
//! module anyway (the web package's wire), so the model JSON has no writer of its own.

use std::borrow::Cow;

use serde::{Serialize, Serializer};

pub mod reader;
pub mod typed;

use reader::Reader;

/// A JSON number as serde_json classifies it: a non-negative integer, a negative integer, or
/// any other number (fraction, exponent, or an integer out of the 64-bit ranges).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Number {
    /// A non-negative integer that fits 64 bits.
    U(u64),
    /// A negative integer that fits 64 bits.
    I(i64),
    /// Any other number, correctly rounded.
    F(f64),
}

/// A JSON value; strings and keys borrow the text when they hold no escape.
#[derive(Debug, Clone, PartialEq)]
pub enum Json<'a> {
    /// `null`.
    Null,
    /// `true` or `false`.
    Bool(bool),
    /// A number.
    Num(Number),
    /// A string.
    Str(Cow<'a, str>),
    /// An array.
    Arr(Vec<Node<'a>>),
    /// An object, its members in document order (duplicates kept), each key with the offset
    /// of its closing quote.
    Obj(Vec<(Cow<'a, str>, usize, Node<'a>)>),
}

/// A value and the byte offsets of its first and last characters in the text (0 for a value
/// built to be written).
#[derive(Debug, Clone, PartialEq)]
pub struct Node<'a> {
    /// Where the value starts, bytes.
    pub at: usize,
    /// Where it ends (its last byte): where serde_json placed an error about it.
    pub end: usize,
    /// The value.
    pub v: Json<'a>,
}

/// What went wrong, and where (a byte offset into the text).
#[derive(Debug, Clone, PartialEq)]
pub struct JsonError {
    /// Where, bytes.
    pub at: usize,
    /// serde_json's wording.
    pub msg: String,
}

/// A `Result` of this module.
pub type JResult<T> = std::result::Result<T, JsonError>;

fn fail<T>(at: usize, msg: impl Into<String>) -> JResult<T> {
    Err(JsonError {
        at,
        msg: msg.into(),
    })
}

/// Line (from 1) and column (from 1; 0 right after a line break) of byte `at` of `text`, as
/// serde_json counts them: its position once it has read that byte (or all, past the end).
pub fn line_column(text: &str, at: usize) -> (u64, u64) {
    let read = &text.as_bytes()[..(at + 1).min(text.len())];
    let line = 1 + read.iter().filter(|&&b| b == b'\n').count();
    let start = read.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
    (line as u64, (read.len() - start) as u64)
}

/// Reads a whole document: one value, with white space around it only.
///
/// # Errors
///
/// The first syntax error, in serde_json's words.
pub fn parse(text: &str) -> JResult<Node<'_>> {
    let mut p = Reader::new(text);
    let v = p.value(0)?;
    if p.peek().is_some() {
        return fail(p.pos, "trailing characters");
    }
    Ok(v)
}

impl<'a> Node<'a> {
    /// A value built to be written.
    pub fn new(v: Json<'a>) -> Self {
        Node { at: 0, end: 0, v }
    }
}

/// A float to be written.
pub fn num(x: f64) -> Node<'static> {
    Node::new(if x.is_finite() {
        Json::Num(Number::F(x))
    } else {
        Json::Null
    })
}

/// An unsigned integer to be written.
pub fn uint(u: usize) -> Node<'static> {
    Node::new(Json::Num(Number::U(u as u64)))
}

/// A string to be written.
pub fn string(s: &str) -> Node<'_> {
    Node::new(Json::Str(Cow::Borrowed(s)))
}

/// An object to be written, its members in this order.
pub fn object<'a>(members: Vec<(&'a str, Node<'a>)>) -> Node<'a> {
    Node::new(Json::Obj(
        members
            .into_iter()
            .map(|(k, v)| (Cow::Borrowed(k), 0, v))
            .collect(),
    ))
}

/// An array to be written.
pub fn array(items: Vec<Node<'_>>) -> Node<'_> {
    Node::new(Json::Arr(items))
}

/// The tree as serde_json writes it: members in document order (duplicates kept), numbers as
/// they were classified, a float that is not finite as `null` (serde_json's rule).
impl Serialize for Node<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error> {
        match &self.v {
            Json::Null => serializer.serialize_unit(),
            Json::Bool(b) => serializer.serialize_bool(*b),
            Json::Num(Number::U(u)) => serializer.serialize_u64(*u),
            Json::Num(Number::I(i)) => serializer.serialize_i64(*i),
            Json::Num(Number::F(x)) => serializer.serialize_f64(*x),
            Json::Str(s) => serializer.serialize_str(s),
            Json::Arr(items) => serializer.collect_seq(items),
            Json::Obj(members) => serializer.collect_map(members.iter().map(|(k, _, v)| (k, v))),
        }
    }
}

/// `value` as JSON text by serde_json: its pretty layout (two-space indents, `"key": value`)
/// when `pretty`, else compact.
pub fn write(value: &Node, pretty: bool) -> String {
    let text = if pretty {
        serde_json::to_string_pretty(value)
    } else {
        serde_json::to_string(value)
    };
    // serde_json fails only on a map key that is not a string, or an error of the value's
    // own `Serialize`; a tree's keys are strings and its `Serialize` has no error.
    text.expect("a JSON tree always serializes")
}

#[cfg(test)]
mod tests;
