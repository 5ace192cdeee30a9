//! The search tree as a checkable proof that no line is worse than the one found.
//!
//! A certificate shows that one line has its value, so `D` is at least that. The tree of a
//! finished search shows the rest: its cells cover both families of lines, every cell it
//! dropped has an upper bound at most the value, and every candidate line of every leaf was
//! evaluated. The cells follow from the halving rule ([`crate::cell`]), so the tree's shape is
//! enough: one code per cell in pre-order, two bits each. `edge-verify`'s `proof` module
//! replays such a file with no code of this crate.
//!
//! # The file (version 1)
//! All integers little-endian.
//!
//! | bytes | what |
//! |---|---|
//! | 8 | `EDISCPRF` |
//! | 4 | version, `1` |
//! | 8 | `N`, the number of points |
//! | 32 | SHA-256 of the points ([`points_sha256`](crate::hash::points_sha256)) |
//! | 4 + L | `L`, then the value as ASCII `p/q` in lowest terms |
//! | 8 + ceil(M/4) | per family (`|slope| <= 1`, then `>= 1`): `M`, then `M` codes |
//!
//! Code `k` of a family sits in bits `2 (k mod 4)` and `2 (k mod 4) + 1` of byte `k / 4`:
//! `0` split, `1` dropped, `2` leaf (`3` is invalid; padding bits are 0). The codes are the
//! family's tree in pre-order: a split cell is followed by its lower half's subtree, then its
//! upper half's. The root is `[-1, 2] x [-1, 2]` in `(u, v)`; a cell halved `du` times along
//! `u` and `dv` times along `v` is split along `u` when `du <= dv` (both below 44), otherwise
//! along the side still below 44; a cell with `du = dv = 44` is not split. The steep family's
//! points are reflected in the diagonal, `(x, y) -> (y, x)`, so that its lines are
//! `x = u (1 - y) + v y`.

use crate::cell::{Cell, Family, MAX_DEPTH};
use num_rational::BigRational;
use std::io::{self, Write};

/// The file's first eight bytes.
pub const MAGIC: &[u8; 8] = b"EDISCPRF";
/// The format version this crate writes.
pub const VERSION: u32 = 1;

/// What the search did with a cell.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Node {
    /// Halved; its two halves follow.
    Split = 0,
    /// Dropped: clipped (no line of the family meets the square through it) or its upper
    /// bound is at most the value.
    Dropped = 1,
    /// A leaf: every candidate line in it was evaluated.
    Leaf = 2,
}

/// The proof of a finished search.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Proof {
    /// The number of points (with multiplicity).
    pub n: u64,
    /// [`points_sha256`](crate::hash::points_sha256) of the points searched.
    pub points_sha256: [u8; 32],
    /// The edge discrepancy the search found.
    pub value: BigRational,
    /// Each family's tree in pre-order (`|slope| <= 1`, then `|slope| >= 1`).
    pub trees: [Vec<Node>; 2],
}

impl Proof {
    /// The file's bytes (module doc).
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut out = Vec::new();
        self.write_to(&mut out)
            .expect("writing to a vector cannot fail");
        out
    }

    /// Writes the file (module doc).
    pub fn write_to(&self, mut w: impl Write) -> io::Result<()> {
        w.write_all(MAGIC)?;
        w.write_all(&VERSION.to_le_bytes())?;
        w.write_all(&self.n.to_le_bytes())?;
        w.write_all(&self.points_sha256)?;
        let value = format!("{}/{}", self.value.numer(), self.value.denom());
        w.write_all(&(value.len() as u32).to_le_bytes())?;
        w.write_all(value.as_bytes())?;
        for tree in &self.trees {
            w.write_all(&(tree.len() as u64).to_le_bytes())?;
            let mut bytes = vec![0u8; tree.len().div_ceil(4)];
            for (k, &node) in tree.iter().enumerate() {
                bytes[k / 4] |= (node as u8) << (2 * (k % 4));
            }
            w.write_all(&bytes)?;
        }
        Ok(())
    }

    /// The number of cells in both trees.
    pub fn cells(&self) -> usize {
        self.trees.iter().map(Vec::len).sum()
    }
}

/// The bit of the family in a [`terminal_key`].
const FAMILY_BIT: u32 = 127;
/// The bit of a path's first halving; halving `t` is bit `PATH_TOP - t`.
const PATH_TOP: u32 = 126;

/// A terminal cell (dropped or a leaf) as one number whose order among the terminals of a
/// search is the pre-order of the tree: the family (bit 127), the path of halvings from the
/// root (`0` lower half, `1` upper half; halving `t` at bit `126 - t`), a 1 after the path, and
/// the code in bits 0 and 1. Terminal cells are never ancestors of each other, so two paths
/// differ at a halving both have, which orders them as pre-order does.
pub(crate) fn terminal_key(cell: &Cell, node: Node) -> u128 {
    debug_assert_ne!(node, Node::Split);
    // Exact: the corners are -1 + 3 i 2^-d.
    let index = |lo: f64, d: u8| ((lo + 1.0) / (3.0 / (1u64 << d) as f64)) as u64;
    let (i, j) = (index(cell.u[0], cell.du), index(cell.v[0], cell.dv));
    let fam = u128::from(cell.family == Family::Steep);
    let depth = u32::from(cell.du + cell.dv);
    let path = if cell.du < MAX_DEPTH && cell.dv < MAX_DEPTH {
        // Both sides below the cap: the halvings alternated u, v, u, ... (u first, since
        // u is halved when du <= dv), so du = dv or du = dv + 1 and the path interleaves the
        // bits of i and j, most significant first.
        let odd = u32::from(cell.du != cell.dv);
        (spread(i) << 1 | spread(j << odd)) >> odd
    } else {
        path_bits(i, j, cell.du, cell.dv)
    };
    let mut key = fam << FAMILY_BIT;
    if depth > 0 {
        key |= path << (PATH_TOP + 1 - depth);
    }
    key |= 1 << (PATH_TOP - depth);
    key | node as u128
}

/// Bit `b` of `x` at bit `2 b` (x below 2^64).
fn spread(x: u64) -> u128 {
    let mut x = u128::from(x);
    x = (x | x << 32) & 0x0000_0000_ffff_ffff_0000_0000_ffff_ffff;
    x = (x | x << 16) & 0x0000_ffff_0000_ffff_0000_ffff_0000_ffff;
    x = (x | x << 8) & 0x00ff_00ff_00ff_00ff_00ff_00ff_00ff_00ff;
    x = (x | x << 4) & 0x0f0f_0f0f_0f0f_0f0f_0f0f_0f0f_0f0f_0f0f;
    x = (x | x << 2) & 0x3333_3333_3333_3333_3333_3333_3333_3333;
    (x | x << 1) & 0x5555_5555_5555_5555_5555_5555_5555_5555
}

/// The path of halvings to the cell with indices `i`, `j` at depths `du`, `dv`, first halving
/// most significant, by the halving rule step by step.
fn path_bits(i: u64, j: u64, du: u8, dv: u8) -> u128 {
    let (mut a, mut b) = (0u8, 0u8);
    let mut path = 0u128;
    for _ in 0..u32::from(du + dv) {
        let along_u = a < MAX_DEPTH && (b >= MAX_DEPTH || a <= b);
        let bit = if along_u {
            a += 1;
            (i >> (du - a)) & 1
        } else {
            b += 1;
            (j >> (dv - b)) & 1
        };
        path = path << 1 | u128::from(bit);
    }
    path
}

/// The depth of a terminal key's cell (halvings from the root).
fn key_depth(key: u128) -> u32 {
    PATH_TOP - (key >> 2).trailing_zeros() - 2
}

/// The trees of both families from the terminal cells of a finished search (any order).
pub(crate) fn trees(mut keys: Vec<u128>) -> [Vec<Node>; 2] {
    keys.sort_unstable();
    let split = keys.partition_point(|k| k >> FAMILY_BIT == 0);
    let (shallow, steep) = keys.split_at(split);
    [shallow, steep].map(|ks| {
        let mut out = Vec::with_capacity(2 * ks.len());
        if !ks.is_empty() {
            let mut pos = 0;
            preorder(ks, &mut pos, 0, 0, &mut out);
            assert_eq!(pos, ks.len(), "bug: terminal cells that no tree reaches");
        }
        out
    })
}

fn preorder(keys: &[u128], pos: &mut usize, path: u128, depth: u32, out: &mut Vec<Node>) {
    let key = *keys
        .get(*pos)
        .expect("bug: the terminal cells do not cover the root");
    let prefix = if depth == 0 {
        0
    } else {
        ((1u128 << depth) - 1) << (PATH_TOP + 1 - depth)
    };
    debug_assert_eq!(key & prefix, path, "bug: a terminal cell off its path");
    if key_depth(key) == depth {
        out.push(match key & 3 {
            1 => Node::Dropped,
            _ => Node::Leaf,
        });
        *pos += 1;
        return;
    }
    out.push(Node::Split);
    preorder(keys, pos, path, depth + 1, out);
    preorder(keys, pos, path | 1 << (PATH_TOP - depth), depth + 1, out);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cell::Half;

    #[test]
    fn keys_order_terminals_in_preorder() {
        // Root split once along u; the lower half split along v; the upper half a leaf.
        let root = Cell::root(Family::Shallow);
        let lo = root.half(true, Half::Low);
        let hi = root.half(true, Half::High);
        let (ll, lh) = (lo.half(false, Half::Low), lo.half(false, Half::High));
        let keys = vec![
            terminal_key(&hi, Node::Leaf),
            terminal_key(&lh, Node::Dropped),
            terminal_key(&ll, Node::Leaf),
        ];
        let [shallow, steep] = trees(keys);
        use Node::*;
        assert_eq!(shallow, [Split, Split, Leaf, Dropped, Leaf]);
        assert!(steep.is_empty());
    }

    #[test]
    fn the_interleaved_path_is_the_halving_rule() {
        let mut seed = 7u64;
        for _ in 0..2000 {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let dv = ((seed >> 33) % 44) as u8;
            let du = dv + ((seed >> 40) & 1) as u8;
            if du >= MAX_DEPTH {
                continue;
            }
            let i = (seed >> 3) & ((1u64 << du) - 1);
            let j = (seed >> 17) & ((1u64 << dv) - 1);
            let w = |d: u8| 3.0 / (1u64 << d) as f64;
            let cell = Cell {
                family: Family::Shallow,
                u: [-1.0 + w(du) * i as f64, -1.0 + w(du) * (i + 1) as f64],
                v: [-1.0 + w(dv) * j as f64, -1.0 + w(dv) * (j + 1) as f64],
                du,
                dv,
            };
            let depth = u32::from(du + dv);
            let want = if depth == 0 {
                0
            } else {
                path_bits(i, j, du, dv) << (PATH_TOP + 1 - depth)
            };
            let got = terminal_key(&cell, Node::Leaf) & !(1u128 << (PATH_TOP - depth)) & !3;
            assert_eq!(got, want, "du {du} dv {dv} i {i} j {j}");
        }
    }

    #[test]
    fn the_file_packs_four_codes_a_byte() {
        let proof = Proof {
            n: 3,
            points_sha256: [7; 32],
            value: BigRational::new(1.into(), 3.into()),
            trees: [
                vec![Node::Split, Node::Leaf, Node::Dropped],
                vec![Node::Leaf],
            ],
        };
        let b = proof.to_bytes();
        assert_eq!(&b[..8], MAGIC);
        let value_at = 8 + 4 + 8 + 32;
        assert_eq!(&b[value_at..value_at + 4], &3u32.to_le_bytes());
        assert_eq!(&b[value_at + 4..value_at + 7], b"1/3");
        let t = value_at + 7;
        assert_eq!(&b[t..t + 8], &3u64.to_le_bytes());
        assert_eq!(b[t + 8], 0b01_10_00);
        assert_eq!(&b[t + 9..t + 17], &1u64.to_le_bytes());
        assert_eq!(b[t + 17], 0b10);
        assert_eq!(b.len(), t + 18);
    }
}
