//! The JSON grammar the model document needs (RFC 8259): a reader into a tree that keeps each
//! value's place in the text, a writer (pretty or compact), and the typed reads with serde's
//! wording of what went wrong.
//!
//! It replaced serde_json in the wasm module (issue 16, target 3; BENCHMARKS.md, run 10):
//! serde_json, its exact float parser and the deserialising code serde generated for the
//! document were 51 KB of the module gzipped, this module's code is about 16 KB of it back.
//! What it reads and writes is serde_json's to the byte: numbers are written
//! by the same shortest round-trip algorithm (zmij, what serde_json uses), read exactly by the
//! standard library's correctly rounded parser (serde_json's `float_roundtrip` gave the same
//! numbers), integers kept as integers as serde_json keeps them, the same escapes and the same
//! pretty layout; the tests below compare the two.

use std::borrow::Cow;

/// The deepest nesting read (serde_json's limit): deeper documents are refused, not allowed
/// to exhaust the stack.
const MAX_DEPTH: usize = 128;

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
    p.ws();
    if p.pos < p.b.len() {
        return fail(p.pos, "trailing characters");
    }
    Ok(v)
}

/// A cursor over the text.
pub struct Reader<'a> {
    text: &'a str,
    b: &'a [u8],
    /// The next byte to read.
    pub pos: usize,
}

impl<'a> Reader<'a> {
    /// A reader at the start of `text`.
    pub fn new(text: &'a str) -> Self {
        Reader {
            text,
            b: text.as_bytes(),
            pos: 0,
        }
    }

    /// Skips white space.
    pub fn ws(&mut self) {
        while let Some(b' ' | b'\n' | b'\t' | b'\r') = self.b.get(self.pos) {
            self.pos += 1;
        }
    }

    /// The next byte after white space, not consumed.
    pub fn peek(&mut self) -> Option<u8> {
        self.ws();
        self.b.get(self.pos).copied()
    }

    /// Consumes `c` after white space, or fails with `eof` at the end and `other` elsewhere.
    pub fn expect(&mut self, c: u8, eof: &str, other: &str) -> JResult<()> {
        match self.peek() {
            Some(x) if x == c => {
                self.pos += 1;
                Ok(())
            }
            Some(_) => fail(self.pos, other),
            None => fail(self.pos, eof),
        }
    }

    /// After an array's `[` (or a `,`), true when the array goes on, false at its `]`.
    pub fn more_elements(&mut self, first: bool) -> JResult<bool> {
        match self.peek() {
            Some(b']') if first => {
                self.pos += 1;
                Ok(false)
            }
            Some(b']') => fail(self.pos, "trailing comma"),
            Some(_) => Ok(true),
            None if first => fail(self.pos, "EOF while parsing a list"),
            None => fail(self.pos, "EOF while parsing a value"),
        }
    }

    /// After an array's element: true at a `,` (consumed), false at the `]` (consumed).
    pub fn element_end(&mut self) -> JResult<bool> {
        self.comma_or(b']', "expected `,` or `]`", "EOF while parsing a list")
    }

    /// After a member of an array or object closed by `close`: true at a `,`, false at
    /// `close` (either consumed); `other` or `eof` (serde_json's words) otherwise.
    fn comma_or(&mut self, close: u8, other: &str, eof: &str) -> JResult<bool> {
        match self.peek() {
            Some(b',') => {
                self.pos += 1;
                Ok(true)
            }
            Some(b) if b == close => {
                self.pos += 1;
                Ok(false)
            }
            Some(_) => fail(self.pos, other),
            None => fail(self.pos, eof),
        }
    }

    /// After an object's `{` (or a `,`): the next key and its `:` read, or `None` at the `}`;
    /// with the key, the offset of its closing quote.
    pub fn next_key(&mut self, first: bool) -> JResult<Option<(Cow<'a, str>, usize)>> {
        match self.peek() {
            Some(b'}') if first => {
                self.pos += 1;
                return Ok(None);
            }
            Some(b'}') => return fail(self.pos, "trailing comma"),
            Some(b'"') => {}
            Some(_) => return fail(self.pos, "key must be a string"),
            None if first => return fail(self.pos, "EOF while parsing an object"),
            None => return fail(self.pos, "EOF while parsing a value"),
        }
        let key = self.string()?;
        let end = self.pos - 1;
        self.expect(b':', "EOF while parsing an object", "expected `:`")?;
        Ok(Some((key, end)))
    }

    /// After an object's member: true at a `,` (consumed), false at the `}` (consumed).
    pub fn member_end(&mut self) -> JResult<bool> {
        self.comma_or(b'}', "expected `,` or `}`", "EOF while parsing an object")
    }

    /// One value at nesting `depth`.
    pub fn value(&mut self, depth: usize) -> JResult<Node<'a>> {
        let at = match self.peek() {
            Some(_) => self.pos,
            None => return fail(self.pos, "EOF while parsing a value"),
        };
        let v = match self.b[at] {
            b'n' => self.word("null", Json::Null)?,
            b't' => self.word("true", Json::Bool(true))?,
            b'f' => self.word("false", Json::Bool(false))?,
            b'"' => Json::Str(self.string()?),
            b'-' | b'0'..=b'9' => Json::Num(self.number()?),
            b'[' | b'{' if depth >= MAX_DEPTH => return fail(at, "recursion limit exceeded"),
            b'[' => {
                self.pos += 1;
                let mut items = Vec::new();
                let mut first = true;
                while self.more_elements(first)? {
                    first = false;
                    items.push(self.value(depth + 1)?);
                    if !self.element_end()? {
                        break;
                    }
                }
                Json::Arr(items)
            }
            b'{' => {
                self.pos += 1;
                let mut members = Vec::new();
                let mut first = true;
                while let Some((key, key_end)) = self.next_key(first)? {
                    first = false;
                    members.push((key, key_end, self.value(depth + 1)?));
                    if !self.member_end()? {
                        break;
                    }
                }
                Json::Obj(members)
            }
            _ => return fail(at, "expected value"),
        };
        Ok(Node {
            at,
            end: self.pos - 1,
            v,
        })
    }

    /// Skips one value (at nesting `depth`), checking its syntax.
    pub fn skip(&mut self, depth: usize) -> JResult<()> {
        self.value(depth).map(drop)
    }

    fn word(&mut self, word: &str, v: Json<'a>) -> JResult<Json<'a>> {
        for (i, &c) in word.as_bytes().iter().enumerate() {
            match self.b.get(self.pos + i) {
                Some(&x) if x == c => {}
                Some(_) => return fail(self.pos + i, "expected ident"),
                None => return fail(self.b.len(), "EOF while parsing a value"),
            }
        }
        self.pos += word.len();
        Ok(v)
    }

    fn digits(&mut self) -> usize {
        let start = self.pos;
        while self.b.get(self.pos).is_some_and(u8::is_ascii_digit) {
            self.pos += 1;
        }
        self.pos - start
    }

    fn number(&mut self) -> JResult<Number> {
        let start = self.pos;
        let negative = self.b[start] == b'-';
        self.pos += usize::from(negative);
        match self.b.get(self.pos) {
            Some(b'0') => {
                self.pos += 1;
                if self.b.get(self.pos).is_some_and(u8::is_ascii_digit) {
                    return fail(self.pos, "invalid number");
                }
            }
            Some(b'1'..=b'9') => {
                self.digits();
            }
            Some(_) => return fail(self.pos, "invalid number"),
            None => return fail(self.pos, "EOF while parsing a value"),
        }
        let mut integer = true;
        if self.b.get(self.pos) == Some(&b'.') {
            integer = false;
            self.pos += 1;
            if self.digits() == 0 {
                return fail(self.pos, invalid_or_eof(self.b, self.pos));
            }
        }
        if let Some(b'e' | b'E') = self.b.get(self.pos) {
            integer = false;
            self.pos += 1;
            if let Some(b'+' | b'-') = self.b.get(self.pos) {
                self.pos += 1;
            }
            if self.digits() == 0 {
                return fail(self.pos, invalid_or_eof(self.b, self.pos));
            }
        }
        let text = &self.text[start..self.pos];
        if integer {
            if !negative {
                if let Ok(u) = text.parse::<u64>() {
                    return Ok(Number::U(u));
                }
            } else if let Ok(i) = text.parse::<i64>() {
                // serde_json reads `-0` as the float -0.0.
                if i != 0 {
                    return Ok(Number::I(i));
                }
            }
        }
        match text.parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(Number::F(x)),
            _ => fail(self.pos, "number out of range"),
        }
    }

    fn hex4(&mut self) -> JResult<u32> {
        let mut v = 0;
        for _ in 0..4 {
            let Some(&c) = self.b.get(self.pos) else {
                return fail(self.pos, "EOF while parsing a string");
            };
            let d = match c {
                b'0'..=b'9' => c - b'0',
                b'a'..=b'f' => c - b'a' + 10,
                b'A'..=b'F' => c - b'A' + 10,
                _ => return fail(self.pos, "invalid escape"),
            };
            v = v * 16 + u32::from(d);
            self.pos += 1;
        }
        Ok(v)
    }

    /// A string from its opening quote.
    fn string(&mut self) -> JResult<Cow<'a, str>> {
        self.pos += 1;
        let start = self.pos;
        let mut owned: Option<String> = None;
        let mut run = start;
        loop {
            let Some(&c) = self.b.get(self.pos) else {
                return fail(self.pos, "EOF while parsing a string");
            };
            match c {
                b'"' => {
                    let tail = &self.text[run..self.pos];
                    self.pos += 1;
                    return Ok(match owned {
                        None => Cow::Borrowed(tail),
                        Some(mut s) => {
                            s.push_str(tail);
                            Cow::Owned(s)
                        }
                    });
                }
                b'\\' => {
                    let s = owned.get_or_insert_with(String::new);
                    s.push_str(&self.text[run..self.pos]);
                    self.pos += 1;
                    let Some(&e) = self.b.get(self.pos) else {
                        return fail(self.pos, "EOF while parsing a string");
                    };
                    self.pos += 1;
                    let ch = match e {
                        b'"' => '"',
                        b'\\' => '\\',
                        b'/' => '/',
                        b'b' => '\u{8}',
                        b'f' => '\u{c}',
                        b'n' => '\n',
                        b'r' => '\r',
                        b't' => '\t',
                        b'u' => {
                            let at = self.pos;
                            let hi = self.hex4()?;
                            let code = if (0xD800..0xDC00).contains(&hi) {
                                if self.b.get(self.pos..self.pos + 2) != Some(b"\\u") {
                                    return fail(self.pos, "unexpected end of hex escape");
                                }
                                self.pos += 2;
                                let lo = self.hex4()?;
                                if !(0xDC00..0xE000).contains(&lo) {
                                    return fail(self.pos, "lone leading surrogate in hex escape");
                                }
                                0x10000 + ((hi - 0xD800) << 10) + (lo - 0xDC00)
                            } else {
                                hi
                            };
                            match char::from_u32(code) {
                                Some(ch) => ch,
                                None => return fail(at, "invalid unicode code point"),
                            }
                        }
                        _ => return fail(self.pos - 1, "invalid escape"),
                    };
                    s.push(ch);
                    run = self.pos;
                }
                0..=0x1F => {
                    return fail(
                        self.pos,
                        "control character (\\u0000-\\u001F) found while parsing a string",
                    )
                }
                _ => self.pos += 1,
            }
        }
    }
}

fn invalid_or_eof(b: &[u8], pos: usize) -> &'static str {
    if pos < b.len() {
        "invalid number"
    } else {
        "EOF while parsing a value"
    }
}

/// serde's words for a value found where another kind was expected.
fn unexpected(v: &Json) -> String {
    match v {
        Json::Null => "null".into(),
        Json::Bool(b) => format!("boolean `{b}`"),
        Json::Num(Number::U(u)) => format!("integer `{u}`"),
        Json::Num(Number::I(i)) => format!("integer `{i}`"),
        Json::Num(Number::F(x)) => {
            let s = x.to_string();
            if s.contains(['.', 'e', 'i', 'N']) {
                format!("floating point `{s}`")
            } else {
                format!("floating point `{s}.0`")
            }
        }
        Json::Str(s) => format!("string {s:?}"),
        Json::Arr(_) => "sequence".into(),
        Json::Obj(_) => "map".into(),
    }
}

/// serde's list of the names a value could have been: `a`, `a` or `b`, one of `a`, `b`, `c`.
fn one_of(names: &[&str]) -> String {
    let quoted: Vec<String> = names.iter().map(|n| format!("`{n}`")).collect();
    match quoted.len() {
        0 => "nothing".into(),
        1 => quoted[0].clone(),
        2 => format!("{} or {}", quoted[0], quoted[1]),
        _ => format!("one of {}", quoted.join(", ")),
    }
}

impl<'a> Node<'a> {
    /// A value built to be written.
    pub fn new(v: Json<'a>) -> Self {
        Node { at: 0, end: 0, v }
    }

    /// The "invalid type" error of this value where `expected` was.
    pub fn invalid_type<T>(&self, expected: &str) -> JResult<T> {
        fail(
            self.end,
            format!("invalid type: {}, expected {expected}", unexpected(&self.v)),
        )
    }

    /// The value as a float (integers convert, as serde_json's do).
    pub fn f64(&self) -> JResult<f64> {
        match self.v {
            Json::Num(Number::U(u)) => Ok(u as f64),
            Json::Num(Number::I(i)) => Ok(i as f64),
            Json::Num(Number::F(x)) => Ok(x),
            _ => self.invalid_type("f64"),
        }
    }

    /// The value as a non-negative integer of at most `max`, named `what` (`usize`, `u32`).
    pub fn uint(&self, max: u64, what: &str) -> JResult<u64> {
        match self.v {
            Json::Num(Number::U(u)) if u <= max => Ok(u),
            Json::Num(Number::U(u)) => fail(
                self.end,
                format!("invalid value: integer `{u}`, expected {what}"),
            ),
            Json::Num(Number::I(i)) => fail(
                self.end,
                format!("invalid value: integer `{i}`, expected {what}"),
            ),
            _ => self.invalid_type(what),
        }
    }

    /// The value as a `usize`.
    pub fn usize(&self) -> JResult<usize> {
        self.uint(usize::MAX as u64, "usize").map(|u| u as usize)
    }

    /// The value as a boolean.
    pub fn bool(&self) -> JResult<bool> {
        match self.v {
            Json::Bool(b) => Ok(b),
            _ => self.invalid_type("a boolean"),
        }
    }

    /// The value as a string.
    pub fn str(&self) -> JResult<&str> {
        match &self.v {
            Json::Str(s) => Ok(s),
            _ => self.invalid_type("a string"),
        }
    }

    /// The value as an array.
    pub fn arr(&self) -> JResult<&[Node<'a>]> {
        match &self.v {
            Json::Arr(items) => Ok(items),
            _ => self.invalid_type("a sequence"),
        }
    }

    /// `None` for `null`, else `read` of the value.
    pub fn opt<T>(&self, read: impl Fn(&Self) -> JResult<T>) -> JResult<Option<T>> {
        match self.v {
            Json::Null => Ok(None),
            _ => read(self).map(Some),
        }
    }

    /// The value as a list of `read` of each element.
    pub fn list<T>(&self, read: impl Fn(&Self) -> JResult<T>) -> JResult<Vec<T>> {
        self.arr()?.iter().map(read).collect()
    }

    /// The value as a pair of `usize` (`[a, b]`).
    pub fn pair(&self) -> JResult<[usize; 2]> {
        match self.arr()? {
            [a, b] => Ok([a.usize()?, b.usize()?]),
            items => fail(
                self.end,
                format!(
                    "invalid length {}, expected an array of length 2",
                    items.len()
                ),
            ),
        }
    }

    /// The string value among `names` (an enum's variants), as its index. Anything but a
    /// string is "expected value", as serde_json words it for an enum.
    pub fn variant(&self, names: &[&str]) -> JResult<usize> {
        let Json::Str(s) = &self.v else {
            return fail(self.at, "expected value");
        };
        names.iter().position(|n| n == s).map_or_else(
            || {
                fail(
                    self.end,
                    format!("unknown variant `{s}`, expected {}", one_of(names)),
                )
            },
            Ok,
        )
    }

    /// The members of an object read as the struct `what` with the fields `names`: each
    /// field's value if given. A repeated field is an error, and so is an unknown one when
    /// `deny_unknown` (serde's `deny_unknown_fields`); otherwise unknown fields are skipped.
    pub fn fields<'n>(
        &'n self,
        what: &str,
        names: &'static [&'static str],
        deny_unknown: bool,
    ) -> JResult<Fields<'n, 'a>> {
        let Json::Obj(members) = &self.v else {
            return self.invalid_type(what);
        };
        let mut found = vec![None; names.len()];
        for (key, key_end, value) in members {
            match names.iter().position(|n| n == key) {
                Some(i) if found[i].is_some() => {
                    return fail(*key_end, format!("duplicate field `{key}`"))
                }
                Some(i) => found[i] = Some(value),
                None if deny_unknown => {
                    return fail(
                        *key_end,
                        format!("unknown field `{key}`, expected {}", one_of(names)),
                    )
                }
                None => {}
            }
        }
        Ok(Fields {
            end: self.end,
            names,
            found,
        })
    }
}

/// An object's fields by name, as [`Node::fields`] found them.
pub struct Fields<'n, 'a> {
    end: usize,
    names: &'static [&'static str],
    found: Vec<Option<&'n Node<'a>>>,
}

impl<'n, 'a> Fields<'n, 'a> {
    fn slot(&self, name: &str) -> Option<&'n Node<'a>> {
        let i = self.names.iter().position(|n| *n == name);
        i.and_then(|i| self.found[i])
    }

    /// The field `name`, required.
    pub fn get(&self, name: &str) -> JResult<&'n Node<'a>> {
        match self.slot(name) {
            Some(v) => Ok(v),
            None => fail(self.end, format!("missing field `{name}`")),
        }
    }

    /// The field `name`, or `None` when it is absent or `null` (serde's `Option` fields).
    pub fn opt<T>(&self, name: &str, read: impl Fn(&Node<'a>) -> JResult<T>) -> JResult<Option<T>> {
        match self.slot(name) {
            None => Ok(None),
            Some(v) => v.opt(read),
        }
    }

    /// The field `name` read by `read`, or `default` when it is absent.
    pub fn or<T>(
        &self,
        name: &str,
        default: T,
        read: impl Fn(&Node<'a>) -> JResult<T>,
    ) -> JResult<T> {
        self.slot(name).map_or(Ok(default), read)
    }
}

/// A float as serde_json writes it: shortest round-trip digits, `null` when not finite.
pub fn f64_text(x: f64) -> String {
    if x.is_finite() {
        zmij::Buffer::new().format_finite(x).to_string()
    } else {
        "null".into()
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

/// `value` as JSON text: serde_json's pretty layout (two-space indents, `"key": value`) when
/// `pretty`, else compact.
pub fn write(value: &Node, pretty: bool) -> String {
    let mut out = String::new();
    write_value(&mut out, &value.v, pretty, 0);
    out
}

fn newline(out: &mut String, depth: usize) {
    out.push('\n');
    for _ in 0..depth {
        out.push_str("  ");
    }
}

fn write_value(out: &mut String, v: &Json, pretty: bool, depth: usize) {
    match v {
        Json::Null => out.push_str("null"),
        Json::Bool(b) => out.push_str(if *b { "true" } else { "false" }),
        Json::Num(Number::U(u)) => out.push_str(&u.to_string()),
        Json::Num(Number::I(i)) => out.push_str(&i.to_string()),
        Json::Num(Number::F(x)) => out.push_str(&f64_text(*x)),
        Json::Str(s) => write_string(out, s),
        Json::Arr(items) => {
            out.push('[');
            for (i, item) in items.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                if pretty {
                    newline(out, depth + 1);
                }
                write_value(out, &item.v, pretty, depth + 1);
            }
            if pretty && !items.is_empty() {
                newline(out, depth);
            }
            out.push(']');
        }
        Json::Obj(members) => {
            out.push('{');
            for (i, (key, _, value)) in members.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                if pretty {
                    newline(out, depth + 1);
                }
                write_string(out, key);
                out.push_str(if pretty { ": " } else { ":" });
                write_value(out, &value.v, pretty, depth + 1);
            }
            if pretty && !members.is_empty() {
                newline(out, depth);
            }
            out.push('}');
        }
    }
}

/// A string with serde_json's escapes: `"`, `\`, and the control characters (short forms
/// where JSON has them, `\u00XX` otherwise); everything else as is.
fn write_string(out: &mut String, s: &str) {
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\u{8}' => out.push_str("\\b"),
            '\u{c}' => out.push_str("\\f"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            c if (c as u32) < 0x20 => {
                out.push_str(&format!("\\u{:04x}", c as u32));
            }
            c => out.push(c),
        }
    }
    out.push('"');
}

#[cfg(test)]
mod tests;
