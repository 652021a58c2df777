//! JSON keys are identifiers (issue 21): no key of the document is a human label with spaces;
//! the static cases' deflection and twist are keyed by case id, their labels a field.

use crate::common::workbook::size_baruna;

/// Every object key of `v`, with its path.
fn keys(v: &serde_json::Value, path: &str, out: &mut Vec<String>) {
    match v {
        serde_json::Value::Object(m) => {
            for (k, x) in m {
                out.push(format!("{path}.{k}"));
                keys(x, &format!("{path}.{k}"), out);
            }
        }
        serde_json::Value::Array(a) => a.iter().for_each(|x| keys(x, &format!("{path}[]"), out)),
        _ => {}
    }
}

#[test]
fn json_keys_are_identifiers_and_static_cases_are_keyed_by_id() {
    let dir = tempfile::tempdir().unwrap();
    let (_, json) = size_baruna(dir.path(), false);
    let doc: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(json).unwrap()).unwrap();
    assert_eq!(doc["schema_version"], 2);
    let mut all = Vec::new();
    keys(&doc, "", &mut all);
    let labels: Vec<&String> =
        all.iter().filter(|k| k.rsplit('.').next().is_some_and(|last| last.contains([' ', ',']))).collect();
    assert!(labels.is_empty(), "keys that are labels: {labels:?}");
    let stiffness = &doc["stiffness"];
    let ids: Vec<&str> =
        stiffness["static_cases"].as_array().unwrap().iter().map(|c| c["case"].as_str().unwrap()).collect();
    for what in ["deflection", "twist"] {
        let got: Vec<&str> = stiffness[what].as_object().unwrap().keys().map(String::as_str).collect();
        assert_eq!(got, ids, "{what}");
    }
    assert!(ids.contains(&"1g-MTOW"), "{ids:?}");
}
