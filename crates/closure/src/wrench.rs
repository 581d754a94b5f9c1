//! Wrenches `(f_x, f_y, m_z / rho)` and a small buffer of them.

use polygrasp_geometry::na;

/// A planar wrench: force `(x, y)` and moment `z`, the moment divided by the grasp's
/// characteristic length `rho` so that all three components are forces.
pub type Wrench = na::Vector3<f64>;

/// Up to [`WrenchSet::INLINE`] wrenches on the stack, more on the heap: the primitive wrenches
/// of a grasp, built without allocating in the common case (three or four contacts).
#[derive(Debug, Clone)]
pub struct WrenchSet {
    inline: [Wrench; WrenchSet::INLINE],
    len: usize,
    heap: Vec<Wrench>,
}

impl WrenchSet {
    /// How many wrenches fit without allocating (six frictional contacts).
    pub const INLINE: usize = 12;

    /// An empty set.
    pub fn new() -> WrenchSet {
        WrenchSet {
            inline: [Wrench::zeros(); WrenchSet::INLINE],
            len: 0,
            heap: Vec::new(),
        }
    }

    /// Empties the set (keeping any heap buffer).
    #[inline]
    pub fn clear(&mut self) {
        self.len = 0;
        self.heap.clear();
    }

    /// Appends a wrench.
    #[inline]
    pub fn push(&mut self, w: Wrench) {
        if self.len < WrenchSet::INLINE {
            self.inline[self.len] = w;
        } else {
            if self.heap.is_empty() {
                self.heap.extend_from_slice(&self.inline);
            }
            self.heap.push(w);
        }
        self.len += 1;
    }

    /// The wrenches, in the order pushed.
    #[inline]
    pub fn as_slice(&self) -> &[Wrench] {
        if self.len <= WrenchSet::INLINE {
            &self.inline[..self.len]
        } else {
            &self.heap
        }
    }

    /// The same wrenches scaled to unit length (a positive scaling changes no positive span),
    /// the form the closure decision works on, in place. Zero wrenches stay zero.
    pub fn normalized(mut self) -> WrenchSet {
        let slice: &mut [Wrench] = if self.len <= WrenchSet::INLINE {
            &mut self.inline[..self.len]
        } else {
            &mut self.heap
        };
        for w in slice {
            let n = w.norm();
            if n > 0.0 {
                *w *= 1.0 / n;
            }
        }
        self
    }
}

impl Default for WrenchSet {
    fn default() -> Self {
        WrenchSet::new()
    }
}
