//! JSON has no NaN or infinity: serde_json writes a non-finite `f64` as
//! `null`. [`read`] reads such a `null` back as `NaN`, so that a metric
//! written to `summary.json` (or a campaign's case record) reads back
//! into the same typed struct (`#[serde(deserialize_with =
//! "crate::nan_as_null::read")]`).

use serde::{Deserialize, Deserializer};

/// A number, or `NaN` for `null`.
pub fn read<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}

#[cfg(test)]
mod tests {
    #[derive(Debug, serde::Deserialize)]
    struct X {
        #[serde(deserialize_with = "super::read")]
        x: f64,
    }

    #[test]
    fn null_reads_as_nan_and_numbers_as_themselves() {
        let v: X = serde_json::from_str(r#"{"x": null}"#).unwrap();
        assert!(v.x.is_nan());
        let v: X = serde_json::from_str(r#"{"x": 2.5}"#).unwrap();
        assert_eq!(v.x, 2.5);
        let v: X = serde_json::from_str(r#"{"x": 3}"#).unwrap();
        assert_eq!(v.x, 3.0);
        assert!(serde_json::from_str::<X>(r#"{"x": "a"}"#).is_err());
    }
}
