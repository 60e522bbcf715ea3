//! Names interned as small numbers, for the GraphML reader's node ids: a hash map with
//! a fast, non-cryptographic hash (rustc's `FxHasher`, from the `rustc-hash` crate; the
//! names come from one file, so flooding is not a concern), and the names in the order
//! they were first met.

use std::borrow::Cow;

/// A `HashMap` with rustc's fast hash (`rustc_hash`).
pub type FastMap<K, V> = rustc_hash::FxHashMap<K, V>;

/// Names and their numbers, `0, 1, …` in the order they were first met.
#[derive(Default)]
pub struct Names<'a> {
    index: FastMap<Cow<'a, str>, u32>,
    pub names: Vec<Cow<'a, str>>,
}

impl<'a> Names<'a> {
    pub fn with_capacity(n: usize) -> Names<'a> {
        Names {
            index: FastMap::with_capacity_and_hasher(n, Default::default()),
            names: Vec::with_capacity(n),
        }
    }

    /// The number of `name`, given it if it is new.
    pub fn intern(&mut self, name: Cow<'a, str>) -> u32 {
        if let Some(&i) = self.index.get(name.as_ref()) {
            return i;
        }
        let i = self.names.len() as u32;
        self.names.push(name.clone());
        self.index.insert(name, i);
        i
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_keep_their_first_number() {
        let mut n = Names::with_capacity(2);
        let got: Vec<u32> = ["Z", "a_long_node_name_17", "Z", "b", "a_long_node_name_17", ""]
            .into_iter()
            .map(|s| n.intern(Cow::Borrowed(s)))
            .collect();
        assert_eq!(got, [0, 1, 0, 2, 1, 3]);
        assert_eq!(n.names, ["Z", "a_long_node_name_17", "b", ""]);
    }
}
