//! The reader: text to a [`Node`] tree, or serde_json's message for the first syntax error
//! and where it is.

use std::borrow::Cow;

use super::{fail, JResult, Json, Node, Number};

/// The deepest nesting read (serde_json's limit): deeper documents are refused, not allowed
/// to exhaust the stack.
const MAX_DEPTH: usize = 128;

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
