//! Values as JSON text with their number arrays kept apart: how the JS API hands out results.
//!
//! A result object built from wasm field by field costs a boundary call per field and per
//! number. As JSON text it costs one, and `JSON.parse` is the fastest object builder a JS
//! engine has. The long number arrays (coefficients, raw signals, curves: most of a result's
//! bytes) skip the text, whose decimal digits would cost more than all the rest: the fields
//! that hold them serialize through [`numbers`], which during [`to_wire`] copies their values
//! into one flat buffer, exactly and in one go (the same array met twice, as a summary's
//! signals borrow their model's coefficients, is copied once), and writes the marker
//! `{"\u0000":[start,len]}` in their place. The shell's `from_wire` (`crate/web/js/wire.js`)
//! parses the text and puts each array back as a plain `Array`, so a result is what
//! `JSON.stringify` round-trips. Outside [`to_wire`] (the model JSON, tests) those
//! fields serialize as the plain arrays they are.

use std::cell::RefCell;
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

use serde::ser::{SerializeMap, Serializer};
use serde::Serialize;

/// A value as [`to_wire`] gives it: JSON text and the numbers its markers point into.
#[derive(Debug, Clone, PartialEq)]
pub struct Wire {
    /// The value as compact JSON, the [`numbers`] fields replaced by `{"\u0000":[start,len]}`.
    pub json: String,
    /// The [`numbers`] fields' values, one after the other.
    pub numbers: Vec<f64>,
}

/// The numbers of a [`to_wire`] so far, and where each array placed in them starts.
#[derive(Default)]
struct Buffer {
    numbers: Vec<f64>,
    /// By the array's address and length: the same array, not an equal one, so that a value
    /// of many equal arrays costs no comparisons (hashing by content would cost as much as
    /// copying).
    placed: HashMap<(usize, usize), usize, BuildHasherDefault<AddressHasher>>,
}

/// The hasher of [`Buffer::placed`], whose keys are this module's own addresses and lengths
/// (never a caller's data, so nothing to flood): a rotate, xor and multiply per word, as
/// rustc's FxHash does. std's SipHash took 14 % of a 16-signal summary's writing (callgrind,
/// natively).
#[derive(Default)]
struct AddressHasher(u64);

impl Hasher for AddressHasher {
    fn write(&mut self, bytes: &[u8]) {
        bytes.iter().for_each(|&b| self.write_u64(u64::from(b)));
    }

    fn write_u64(&mut self, word: u64) {
        self.0 = (self.0.rotate_left(5) ^ word).wrapping_mul(0x517c_c1b7_2722_0a95);
    }

    fn write_usize(&mut self, word: usize) {
        self.write_u64(word as u64);
    }

    fn finish(&self) -> u64 {
        // The product's low bits, which pick the bucket, depend only on the words' low bits
        // (zero in an aligned address): the high bits are brought down.
        self.0.rotate_left(26)
    }
}

impl Buffer {
    /// Where `values` start in the buffer: an array placed before (the same memory, as when
    /// a summary's signal borrows its model's coefficients) is shared, so its numbers cross
    /// once and JS gets one array for both.
    fn place(&mut self, values: &[f64]) -> usize {
        let key = (values.as_ptr() as usize, values.len());
        if let Some(&start) = self.placed.get(&key) {
            return start;
        }
        let start = self.numbers.len();
        self.numbers.extend_from_slice(values);
        // An empty slice's address says nothing: each gets its own (empty) place.
        if !values.is_empty() {
            self.placed.insert(key, start);
        }
        start
    }
}

thread_local! {
    /// The buffer of the [`to_wire`] running on this thread, if one is.
    static BUFFER: RefCell<Option<Buffer>> = const { RefCell::new(None) };
}

/// Empties [`BUFFER`] when dropped, so that a serialization that fails (or unwinds) leaves no
/// buffer behind for the next, plain one.
struct Active;

impl Drop for Active {
    fn drop(&mut self) {
        BUFFER.with_borrow_mut(|b| *b = None);
    }
}

/// `#[serde(serialize_with = "crate::wire::numbers")]` for a number array that may be long:
/// apart from the text inside [`to_wire`], a plain sequence anywhere else.
///
/// # Errors
///
/// What the serializer's own sequence or map writing returns.
pub fn numbers<S: Serializer>(values: &[f64], serializer: S) -> Result<S::Ok, S::Error> {
    let start = BUFFER.with_borrow_mut(|b| b.as_mut().map(|b| b.place(values)));
    match start {
        Some(start) => {
            let mut marker = serializer.serialize_map(Some(1))?;
            marker.serialize_entry("\u{0}", &[start, values.len()])?;
            marker.end()
        }
        None => values.serialize(serializer),
    }
}

/// [`numbers`] for an optional array (`null` when `None`).
///
/// # Errors
///
/// As [`numbers`].
pub fn optional_numbers<S: Serializer>(
    values: &Option<Vec<f64>>,
    serializer: S,
) -> Result<S::Ok, S::Error> {
    match values {
        Some(values) => numbers(values, serializer),
        None => serializer.serialize_none(),
    }
}

/// A number array serialized by [`numbers`] (for a hand-written `Serialize`).
pub struct Numbers<'a>(pub &'a [f64]);

impl Serialize for Numbers<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        numbers(self.0, serializer)
    }
}

/// An optional number array serialized by [`optional_numbers`].
pub struct OptionalNumbers<'a>(pub &'a Option<Vec<f64>>);

impl Serialize for OptionalNumbers<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        optional_numbers(self.0, serializer)
    }
}

/// Writes `value` as compact JSON with its [`numbers`] fields apart (see the module's text).
///
/// # Errors
///
/// What `serde_json` refuses: a map whose keys are not strings or numbers, or a value whose
/// `Serialize` fails.
pub fn to_wire<T: Serialize + ?Sized>(value: &T) -> serde_json::Result<Wire> {
    BUFFER.with_borrow_mut(|b| *b = Some(Buffer::default()));
    let active = Active;
    let json = serde_json::to_string(value)?;
    let numbers = BUFFER
        .with_borrow_mut(Option::take)
        .unwrap_or_default()
        .numbers;
    drop(active);
    Ok(Wire { json, numbers })
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::{json, Value};

    /// What `from_wire` does in JS: the markers replaced by their arrays.
    fn assemble(wire: &Wire) -> Value {
        fn fix(v: Value, numbers: &[f64]) -> Value {
            match v {
                Value::Array(a) => Value::Array(a.into_iter().map(|v| fix(v, numbers)).collect()),
                Value::Object(o) => match o.get("\u{0}") {
                    Some(m) => {
                        let start = m[0].as_u64().unwrap() as usize;
                        let len = m[1].as_u64().unwrap() as usize;
                        let values = &numbers[start..start + len];
                        Value::Array(values.iter().map(|&x| json!(x)).collect())
                    }
                    None => {
                        Value::Object(o.into_iter().map(|(k, v)| (k, fix(v, numbers))).collect())
                    }
                },
                v => v,
            }
        }
        fix(serde_json::from_str(&wire.json).unwrap(), &wire.numbers)
    }

    /// Every number of a JSON value as `f64` (integers and floats alike, as in JS).
    fn as_js(v: Value) -> Value {
        match v {
            Value::Number(n) => json!(n.as_f64().unwrap()),
            Value::Array(a) => Value::Array(a.into_iter().map(as_js).collect()),
            Value::Object(o) => Value::Object(o.into_iter().map(|(k, v)| (k, as_js(v))).collect()),
            v => v,
        }
    }

    /// `value` through the wire is what plain JSON gives.
    fn round_trip<T: Serialize>(value: &T) -> Wire {
        let wire = to_wire(value).unwrap();
        let plain = serde_json::to_value(value).unwrap();
        assert_eq!(as_js(assemble(&wire)), as_js(plain), "{}", wire.json);
        wire
    }

    #[derive(Serialize)]
    struct S {
        name: &'static str,
        scalar: f64,
        #[serde(serialize_with = "numbers")]
        values: Vec<f64>,
        #[serde(serialize_with = "optional_numbers")]
        none: Option<Vec<f64>>,
        #[serde(serialize_with = "optional_numbers")]
        some: Option<Vec<f64>>,
        #[serde(serialize_with = "numbers")]
        empty: Vec<f64>,
        points: Vec<[f64; 3]>,
    }

    fn example() -> S {
        S {
            name: "FL Knee",
            scalar: 0.1 + 0.2,
            values: vec![1.0, -0.0, 1e-300, std::f64::consts::PI, 3.0],
            none: None,
            some: Some(vec![7.5]),
            empty: vec![],
            points: vec![[1.5, 2.5, 3.5]],
        }
    }

    #[test]
    fn number_arrays_go_apart_and_come_back_exactly() {
        let s = example();
        let wire = round_trip(&s);
        assert!(!wire.json.contains("3.141592653589793"), "{}", wire.json);
        assert_eq!(&wire.numbers[..5], &s.values[..]);
        assert!(wire.numbers[1].is_sign_negative(), "-0 kept");
        assert_eq!(wire.numbers.len(), 6);
        assert!(
            wire.json.contains("\"scalar\":0.30000000000000004"),
            "{}",
            wire.json
        );
        assert!(
            wire.json.contains("\"points\":[[1.5,2.5,3.5]]"),
            "{}",
            wire.json
        );
        assert!(wire.json.contains("\"none\":null"), "{}", wire.json);
        // The same array met twice crosses once; an equal copy gets its own place.
        #[derive(Serialize)]
        struct Twice<'a> {
            #[serde(serialize_with = "numbers")]
            a: &'a [f64],
            #[serde(serialize_with = "numbers")]
            b: &'a [f64],
        }
        let s = example();
        let wire = round_trip(&Twice {
            a: &s.values,
            b: &s.values,
        });
        assert_eq!(wire.numbers.len(), 5);
        let marker = "{\"\\u0000\":[0,5]}";
        assert_eq!(wire.json, format!("{{\"a\":{marker},\"b\":{marker}}}"));
        let copy = s.values.clone();
        assert_eq!(
            round_trip(&Twice {
                a: &s.values,
                b: &copy
            })
            .numbers
            .len(),
            10
        );
        assert_eq!(round_trip(&vec![example(), example()]).numbers.len(), 12);
    }

    #[test]
    fn outside_the_wire_the_fields_are_plain_arrays() {
        let text = serde_json::to_string(&example()).unwrap();
        assert!(
            text.contains("\"values\":[1.0,-0.0,1e-300,3.141592653589793,3.0]"),
            "{text}"
        );
        // And after a wire: nothing is left switched on.
        to_wire(&example()).unwrap();
        assert_eq!(serde_json::to_string(&example()).unwrap(), text);
    }

    #[test]
    fn an_analysis_summary_crosses_whole() {
        let text = gaitwave_fixtures::JONES;
        let settings = gaitwave::Settings::from_options(&gaitwave::Options {
            fps: Some(15.0),
            ..Default::default()
        })
        .unwrap();
        let analysis = gaitwave::analyze(text, &settings).unwrap();
        let wire = round_trip(&crate::summary::summary(&analysis));
        // Every coefficient crosses apart from the text, and the signals' copies of their
        // model's coefficients are not sent twice.
        let plain = serde_json::to_string(&crate::summary::summary(&analysis)).unwrap();
        assert!(
            plain.len() > 4 * wire.json.len(),
            "{} {}",
            plain.len(),
            wire.json.len()
        );
        let coefficients: usize = (analysis.model.signals.iter())
            .map(|s| s.amplitude.len() + s.phase.len())
            .sum();
        let raw: usize = crate::summary::summary(&analysis)
            .signals
            .iter()
            .map(|s| s.raw.len())
            .sum();
        assert!(
            wire.numbers.len() <= coefficients + raw,
            "{}",
            wire.numbers.len()
        );
        round_trip(&analysis.model);
    }
}
