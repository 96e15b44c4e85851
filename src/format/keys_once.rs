//! A JSON document whose objects each give a key once. serde_json keeps the
//! last of two equal keys when it reads into a map, and a typed read stops
//! at its first error, so a key given twice could pass silently wherever a
//! reader was lenient; this walk finds the first one, at its place.

use serde::de::{Deserialize, Deserializer, Error, MapAccess, SeqAccess, Visitor};
use std::fmt;

/// Any JSON value, read only to find a key given twice in one object.
pub struct KeysOnce;

impl<'de> Deserialize<'de> for KeysOnce {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(Walk)
    }
}

struct Walk;

impl<'de> Visitor<'de> for Walk {
    type Value = KeysOnce;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a JSON value")
    }

    fn visit_bool<E>(self, _: bool) -> Result<KeysOnce, E> {
        Ok(KeysOnce)
    }
    fn visit_i64<E>(self, _: i64) -> Result<KeysOnce, E> {
        Ok(KeysOnce)
    }
    fn visit_u64<E>(self, _: u64) -> Result<KeysOnce, E> {
        Ok(KeysOnce)
    }
    fn visit_f64<E>(self, _: f64) -> Result<KeysOnce, E> {
        Ok(KeysOnce)
    }
    fn visit_str<E>(self, _: &str) -> Result<KeysOnce, E> {
        Ok(KeysOnce)
    }
    fn visit_unit<E>(self) -> Result<KeysOnce, E> {
        Ok(KeysOnce)
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<KeysOnce, A::Error> {
        while seq.next_element::<KeysOnce>()?.is_some() {}
        Ok(KeysOnce)
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<KeysOnce, A::Error> {
        let mut seen = rustc_hash::FxHashSet::<String>::default();
        while let Some(key) = map.next_key::<String>()? {
            if !seen.insert(key.clone()) {
                return Err(A::Error::custom(format!(
                    "the key \"{}\" is given twice in one object",
                    crate::error::excerpt(&key)
                )));
            }
            map.next_value::<KeysOnce>()?;
        }
        Ok(KeysOnce)
    }
}

#[cfg(test)]
mod tests {
    use super::KeysOnce;

    #[test]
    fn a_key_twice_is_found_at_its_line_at_any_depth() {
        let ok = r#"[{"a": 1, "b": [{"a": 2}, {"a": 3}]}]"#;
        assert!(serde_json::from_str::<KeysOnce>(ok).is_ok());
        let twice = "[{\"a\": 1,\n \"b\": [{\"c\": 2,\n \"c\": 3}]}]";
        let e = serde_json::from_str::<KeysOnce>(twice).err().unwrap();
        assert_eq!(e.line(), 3, "{e}");
        assert!(e.to_string().contains("\"c\" is given twice"), "{e}");
    }
}
