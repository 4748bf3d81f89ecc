//! Start values of a run: what the model as it stands sets, and what a fit changes.

/// Start values to set before initialization: (variable name, value; Booleans as 0/1).
pub type Settings = Vec<(String, f64)>;

/// `settings` with `name` set to `value` (replacing an earlier value of it).
pub fn set(settings: &Settings, name: &str, value: f64) -> Settings {
    let mut s: Settings = settings.iter().filter(|(n, _)| n != name).cloned().collect();
    s.push((name.to_string(), value));
    s
}

/// `a` with every setting of `b` on top.
pub fn set_all(a: &Settings, b: &Settings) -> Settings {
    let mut s = a.clone();
    for (n, v) in b {
        s = set(&s, n, *v);
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_later_value_replaces_an_earlier_one() {
        let a = vec![("x".to_string(), 1.0), ("y".to_string(), 2.0)];
        assert_eq!(set(&a, "x", 3.0), vec![("y".to_string(), 2.0), ("x".to_string(), 3.0)]);
        let b = vec![("y".to_string(), 5.0)];
        assert_eq!(set_all(&a, &b), vec![("x".to_string(), 1.0), ("y".to_string(), 5.0)]);
    }
}
