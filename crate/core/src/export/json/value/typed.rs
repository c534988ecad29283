//! The typed reads of a [`Node`]: a float, an integer, a string, a struct's fields, ... or
//! the error serde would give for the value, where serde_json would place it.

use super::{fail, JResult, Json, Node, Number};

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
