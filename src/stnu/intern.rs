//! Names interned as small numbers, for the GraphML reader's node ids: a hash map with
//! a fast, non-cryptographic hash (the multiply-and-rotate of rustc's `FxHasher`;
//! the names come from one file and are few, so flooding is not a concern), and the
//! names in the order they were first met.

use std::borrow::Cow;
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

/// rustc's `FxHasher`: a word at a time, rotate, xor, multiply.
#[derive(Default, Clone, Copy)]
pub struct FastHasher(u64);

const SEED: u64 = 0x51_7c_c1_b7_27_22_0a_95;

impl FastHasher {
    fn add(&mut self, word: u64) {
        self.0 = (self.0.rotate_left(5) ^ word).wrapping_mul(SEED);
    }
}

impl Hasher for FastHasher {
    fn write(&mut self, bytes: &[u8]) {
        let mut chunks = bytes.chunks_exact(8);
        for c in &mut chunks {
            self.add(u64::from_le_bytes(c.try_into().unwrap_or_default()));
        }
        let mut last = [0u8; 8];
        let rest = chunks.remainder();
        last[..rest.len()].copy_from_slice(rest);
        self.add(u64::from_le_bytes(last) ^ ((rest.len() as u64) << 56));
    }

    fn write_u8(&mut self, i: u8) {
        self.add(u64::from(i));
    }

    fn write_usize(&mut self, i: usize) {
        self.add(i as u64);
    }

    fn finish(&self) -> u64 {
        self.0
    }
}

/// A `HashMap` with [`FastHasher`].
pub type FastMap<K, V> = HashMap<K, V, BuildHasherDefault<FastHasher>>;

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

    #[test]
    fn the_hash_tells_lengths_and_bytes_apart() {
        let hash = |b: &[u8]| {
            let mut h = FastHasher::default();
            h.write(b);
            h.finish()
        };
        let words: [&[u8]; 5] = [b"", b"\0", b"\0\0", b"n1", b"n10"];
        for (i, a) in words.iter().enumerate() {
            for b in &words[i + 1..] {
                assert_ne!(hash(a), hash(b), "{a:?} {b:?}");
            }
        }
    }
}
