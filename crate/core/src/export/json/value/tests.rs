//! The reader and the tree's writing against serde_json, and the typed reads' messages.

use super::*;

/// A float as [`write`] writes it.
fn f64_text(x: f64) -> String {
    write(&Node::new(Json::Num(Number::F(x))), false)
}

/// Our tree as a serde_json value, to compare the two readers.
fn to_serde(v: &Json) -> serde_json::Value {
    match v {
        Json::Null => serde_json::Value::Null,
        Json::Bool(b) => (*b).into(),
        Json::Num(Number::U(u)) => (*u).into(),
        Json::Num(Number::I(i)) => (*i).into(),
        Json::Num(Number::F(x)) => serde_json::Number::from_f64(*x).unwrap().into(),
        Json::Str(s) => s.to_string().into(),
        Json::Arr(items) => items.iter().map(|n| to_serde(&n.v)).collect(),
        Json::Obj(members) => {
            let mut map = serde_json::Map::new();
            for (k, _, n) in members {
                map.insert(k.to_string(), to_serde(&n.v));
            }
            map.into()
        }
    }
}

const DOCS: &[&str] = &[
    "0",
    "-0",
    "-0.0",
    "1e400",
    "[1, -2, 3.5, 1e-7, 1E+20, 18446744073709551615, 18446744073709551616, -9223372036854775808, -9223372036854775809]",
    "[0.1, 2.2250738585072011e-308, 4.9e-324, 1.7976931348623157e308, 123456789012345678901234567890]",
    "{\"a\": \"x\\\"y\\\\z\\/\\b\\f\\n\\r\\t\\u00e9\\ud83d\\ude00\", \"b\": [true, false, null], \"c\": {}}",
    "  {\"a\":[],\"a\":[[]]}  ",
    "",
    "[1,]",
    "{\"a\":1,}",
    "{\"a\" 1}",
    "{1: 2}",
    "[1 2]",
    "01",
    "1.",
    "-",
    "1e",
    "nul",
    "\"abc",
    "\"\\x\"",
    "\"\\ud800\"",
    "\"a\nb\"",
    "[1] 2",
    "x",
    "[",
    "{",
    "{\"a\"",
    "{\"a\":",
    "{\"a\":1",
    "[1,",
    "[1, ",
    "{\"a\":1,",
    "{\"a\":1, ",
    "[1,\n2,\n\n",
    "{\"a\": nul}",
    "[tru]",
];

#[test]
fn reads_what_serde_json_reads() {
    let mut bad = Vec::new();
    for doc in DOCS {
        let ours = parse(doc);
        let theirs = serde_json::from_str::<serde_json::Value>(doc);
        match (&ours, &theirs) {
            (Ok(a), Ok(b)) => assert_eq!(&to_serde(&a.v), b, "{doc}"),
            (Err(a), Err(b)) => {
                let b = b.to_string();
                let (line, column) = line_column(doc, a.at);
                let ours = format!("{} at line {line} column {column}", a.msg);
                if b != ours {
                    bad.push(format!("{doc:?}: ours {ours:?}, serde_json {b:?}"));
                }
            }
            _ => bad.push(format!("{doc}: ours {ours:?}, serde_json {theirs:?}")),
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
    // Floats bit for bit (serde_json's Value compares -0.0 equal to 0.0).
    let Json::Num(Number::F(z)) = parse("-0").unwrap().v else {
        panic!()
    };
    assert!(z == 0.0 && z.is_sign_negative());
    let deep = "[".repeat(200) + &"]".repeat(200);
    assert_eq!(parse(&deep).unwrap_err().msg, "recursion limit exceeded");
}

#[test]
fn writes_what_serde_json_writes() {
    for doc in DOCS {
        let (Ok(ours), Ok(theirs)) = (parse(doc), serde_json::from_str::<serde_json::Value>(doc))
        else {
            continue;
        };
        // serde_json's Value sorts keys and keeps the last of a repeated one.
        if doc.contains("\"a\":[]") {
            continue;
        }
        assert_eq!(
            write(&ours, true),
            serde_json::to_string_pretty(&theirs).unwrap(),
            "{doc}"
        );
        assert_eq!(
            write(&ours, false),
            serde_json::to_string(&theirs).unwrap(),
            "{doc}"
        );
    }
    let control = string("\u{1}\u{1f}\u{7f}é\"");
    assert_eq!(
        write(&control, false),
        serde_json::to_string("\u{1}\u{1f}\u{7f}é\"").unwrap()
    );
    for x in [
        0.0,
        -0.0,
        1.0,
        0.1,
        1e-7,
        1.5e300,
        123456789.0,
        1e16,
        1e15,
        f64::MIN_POSITIVE,
    ] {
        assert_eq!(f64_text(x), serde_json::to_string(&x).unwrap());
    }
    assert_eq!(f64_text(f64::NAN), "null");
}

#[test]
fn typed_reads_word_errors_as_serde_does() {
    let doc =
        parse("{\"a\": null, \"b\": -1, \"c\": 2.0, \"d\": \"z\", \"e\": [1, 2, 3]}").unwrap();
    let f = doc
        .fields("struct T", &["a", "b", "c", "d", "e", "f"], true)
        .unwrap();
    let msg = |r: JResult<()>| r.unwrap_err().msg;
    assert_eq!(
        msg(f.get("a").unwrap().f64().map(drop)),
        "invalid type: null, expected f64"
    );
    assert_eq!(
        msg(f.get("b").unwrap().usize().map(drop)),
        "invalid value: integer `-1`, expected usize"
    );
    assert_eq!(
        msg(f.get("c").unwrap().usize().map(drop)),
        "invalid type: floating point `2.0`, expected usize"
    );
    assert_eq!(
        msg(f.get("d").unwrap().variant(&["angle", "x", "y"]).map(drop)),
        "unknown variant `z`, expected one of `angle`, `x`, `y`"
    );
    assert_eq!(
        msg(f.get("e").unwrap().pair().map(drop)),
        "invalid length 3, expected an array of length 2"
    );
    assert_eq!(msg(f.get("f").map(drop)), "missing field `f`");
    assert_eq!(f.opt("a", Node::f64).unwrap(), None);
    assert_eq!(f.or("f", 7, Node::usize).unwrap(), 7);
    assert_eq!(
        doc.fields("struct T", &["a", "b"], true).err().unwrap().msg,
        "unknown field `c`, expected `a` or `b`"
    );
    let twice = parse("{\"a\": 1, \"a\": 2}").unwrap();
    assert_eq!(
        twice.fields("struct T", &["a"], false).err().unwrap().msg,
        "duplicate field `a`"
    );
    assert_eq!(
        parse("[]")
            .unwrap()
            .fields("struct T", &["a"], false)
            .err()
            .unwrap()
            .msg,
        "invalid type: sequence, expected struct T"
    );
}
