//! Contacts placed on a polygon, and the grasp they make.

use crate::pow2;
use crate::wrench::{Wrench, WrenchSet};
use crate::{ClosureError, ContactModel};
use polygrasp_geometry::{check_parameter, cross, Point, Polygon, Vector};

/// A contact as a user states it: an edge, an edge parameter `s` in `(0, 1)`, and a model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    /// The edge, numbered from 0 in counter-clockwise order.
    pub edge: usize,
    /// The edge parameter, strictly inside `(0, 1)`.
    pub s: f64,
    /// The contact model.
    pub model: ContactModel,
}

impl Contact {
    /// A frictional contact.
    pub fn frictional(edge: usize, s: f64, mu: f64) -> Contact {
        Contact {
            edge,
            s,
            model: ContactModel::Frictional { mu },
        }
    }

    /// A frictionless contact.
    pub fn frictionless(edge: usize, s: f64) -> Contact {
        Contact {
            edge,
            s,
            model: ContactModel::Frictionless,
        }
    }
}

/// A contact resolved on its polygon: its point, inward normal `n` and tangent `t = (n_y, -n_x)`
/// (eq. 1), and its position `r` measured from the grasp's center (eq. 3.c).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlacedContact {
    /// The edge.
    pub edge: usize,
    /// The edge parameter.
    pub s: f64,
    /// The model.
    pub model: ContactModel,
    /// The contact point.
    pub point: Point,
    /// The inward unit normal `n`.
    pub normal: Vector,
    /// The unit tangent `t = (n_y, -n_x)`.
    pub tangent: Vector,
    /// `r = point - center`.
    pub r: Vector,
    /// The start vertex of the contact's edge (`s = 0`).
    pub edge_start: Point,
    /// The end vertex of the contact's edge (`s = 1`).
    pub edge_end: Point,
}

impl PlacedContact {
    /// Whether `other` is at this contact's point by its input: the same edge and the same `s`,
    /// bit for bit (so the same exact point, whatever the floats of the point itself).
    pub(crate) fn at_point_of(&self, other: &PlacedContact) -> bool {
        self.edge == other.edge
            && self.s.to_bits() == other.s.to_bits()
            && self.edge_start == other.edge_start
            && self.edge_end == other.edge_end
    }

    /// Whether `other` is this contact again: at its point with the same model (the same `mu`,
    /// bit for bit), so with the same exact primitive wrenches.
    pub(crate) fn coincides(&self, other: &PlacedContact) -> bool {
        self.at_point_of(other)
            && match (self.model, other.model) {
                (ContactModel::Frictional { mu: a }, ContactModel::Frictional { mu: b }) => {
                    a.to_bits() == b.to_bits()
                }
                (ContactModel::Frictionless, ContactModel::Frictionless) => true,
                _ => false,
            }
    }

    /// A filler for unused inline slots, never read.
    const UNSET: PlacedContact = PlacedContact {
        edge: 0,
        s: 0.0,
        model: ContactModel::Frictionless,
        point: Point::new(0.0, 0.0),
        normal: Vector::new(0.0, 0.0),
        tangent: Vector::new(0.0, 0.0),
        r: Vector::new(0.0, 0.0),
        edge_start: Point::new(0.0, 0.0),
        edge_end: Point::new(0.0, 0.0),
    };

    /// The moment `r x f` about the center of a unit force `f` at this contact.
    #[inline]
    pub fn moment(&self, f: &Vector) -> f64 {
        cross(&self.r, f)
    }

    /// The primitive forces of this contact: `n + mu t` and `n - mu t` when frictional (the two
    /// edges of the planar friction cone, not normalised), `n` when frictionless.
    pub fn primitive_forces(&self) -> ([Vector; 2], usize) {
        match self.model {
            ContactModel::Frictional { mu } => (
                [
                    self.normal + self.tangent * mu,
                    self.normal - self.tangent * mu,
                ],
                2,
            ),
            ContactModel::Frictionless => ([self.normal, self.normal], 1),
        }
    }
}

/// Contacts on one polygon, with moments taken about `center` and divided by `rho`.
///
/// `rho` is the characteristic length: the largest distance from the center to a vertex, so that
/// a torque over `rho` is a force and tolerances mean the same on every object (DESIGN §3).
#[derive(Debug, Clone, PartialEq)]
pub struct Grasp {
    center: Point,
    rho: f64,
    contacts: Placed,
    demand: Option<Demand>,
}

/// How many placed contacts a grasp keeps inline.
const INLINE_CONTACTS: usize = 4;

/// A grasp's placed contacts: up to [`INLINE_CONTACTS`] inside the grasp itself, more on the heap.
/// Inline, a sequence of grasps in memory is one stride the processor prefetches: a heap list
/// per grasp cost the hull verdict a cache miss on its first read (a third of its time over
/// 5,000 scenes).
#[derive(Debug, Clone)]
#[expect(
    clippy::large_enum_variant,
    reason = "the contacts are inline on purpose: that is the point"
)]
enum Placed {
    Inline {
        len: usize,
        items: [PlacedContact; INLINE_CONTACTS],
    },
    Heap(Vec<PlacedContact>),
}

impl Placed {
    /// No contacts, inline.
    const EMPTY: Placed = Placed::Inline {
        len: 0,
        items: [PlacedContact::UNSET; INLINE_CONTACTS],
    };
}

impl std::ops::Deref for Placed {
    type Target = [PlacedContact];
    #[inline]
    fn deref(&self) -> &[PlacedContact] {
        match self {
            Placed::Inline { len, items } => &items[..*len],
            Placed::Heap(v) => v,
        }
    }
}

impl std::ops::DerefMut for Placed {
    #[inline]
    fn deref_mut(&mut self) -> &mut [PlacedContact] {
        match self {
            Placed::Inline { len, items } => &mut items[..*len],
            Placed::Heap(v) => v,
        }
    }
}

impl PartialEq for Placed {
    fn eq(&self, other: &Placed) -> bool {
        **self == **other
    }
}

/// A wrench the contacts must be able to apply: force `(fx, fy)` and moment `mz` about the
/// grasp's center, in the units of `forces --wrench` (the moment not divided by `rho`).
///
/// With a demand `w`, the hull verdict (and every sweep built on it) asks whether `w` lies in the
/// interior of the cone of the primitive wrenches, which holds exactly when they and `-w`
/// together positively span R^3: if `w` is interior, `v + t w` is in the cone for any `v` and a
/// large `t`, so `v = (v + t w) + t (-w)`; if it is not, a plane through the origin supports the
/// cone with `w` on its far side or on it, and no vector beyond it is spanned. So the demand is
/// one more primitive wrench, `-w`, and the determinants stay affine in each `s` (its moment is
/// constant). Only the magnitude-free direction of `w` matters. Closure is the demand `None`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Demand {
    /// Force, x.
    pub fx: f64,
    /// Force, y.
    pub fy: f64,
    /// Moment about the center.
    pub mz: f64,
}

impl Grasp {
    /// Places `contacts` on `polygon`, with moments about `center` (the area centroid when
    /// `None`). Refuses an edge out of range, an `s` outside `(0, 1)` or at a vertex, and a
    /// frictional `mu` outside [`MU_MIN`](crate::model::MU_MIN) to
    /// [`MU_MAX`](crate::model::MU_MAX).
    pub fn new(
        polygon: &Polygon,
        center: Option<Point>,
        contacts: &[Contact],
    ) -> Result<Grasp, ClosureError> {
        let center = center.unwrap_or_else(|| polygon.centroid());
        if !(center.x.is_finite() && center.y.is_finite()) {
            return Err(ClosureError::NonFiniteCenter);
        }
        let rho = polygon.max_radius(&center);
        Grasp::in_frame(polygon, center, rho, contacts)
    }

    /// [`Grasp::new`] with the center and `rho` already known (as [`Part`](crate::part::Part)
    /// keeps them for many grasps of one polygon): `rho` must be `polygon.max_radius(&center)`
    /// and `center` finite. Up to four contacts are placed straight into the grasp, with no
    /// allocation.
    pub fn in_frame(
        polygon: &Polygon,
        center: Point,
        rho: f64,
        contacts: &[Contact],
    ) -> Result<Grasp, ClosureError> {
        let mut grasp = Grasp {
            center,
            rho,
            contacts: Placed::EMPTY,
            demand: None,
        };
        grasp.refill_in_frame(polygon, center, rho, contacts)?;
        Ok(grasp)
    }

    /// [`Grasp::in_frame`] into `self`, in place: the arrays path builds one grasp a row, and
    /// up to four contacts are placed straight into the grasp's own storage (no copy of the
    /// grasp, no allocation). On an error `self` holds no contacts.
    ///
    /// ```
    /// use polygrasp_closure::{Contact, Grasp};
    /// use polygrasp_geometry::Polygon;
    /// let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
    /// let center = square.centroid();
    /// let rho = square.max_radius(&center);
    /// let mut grasp = Grasp::in_frame(&square, center, rho, &[]).unwrap();
    /// for contacts in [
    ///     vec![Contact::frictional(0, 0.3, 0.5), Contact::frictional(2, 0.6, 0.5)],
    ///     vec![Contact::frictionless(1, 0.5); 6],
    ///     vec![Contact::frictional(3, 0.2, 1.0)],
    /// ] {
    ///     grasp.refill_in_frame(&square, center, rho, &contacts).unwrap();
    ///     let fresh = Grasp::in_frame(&square, center, rho, &contacts).unwrap();
    ///     assert_eq!(grasp.contacts(), fresh.contacts());
    /// }
    /// // A contact that cannot be placed leaves none behind, however many there were.
    /// let bad = [Contact::frictional(0, 0.5, 0.5), Contact::frictional(9, 0.5, 0.5)];
    /// assert!(grasp.refill_in_frame(&square, center, rho, &bad).is_err());
    /// assert!(grasp.contacts().is_empty());
    /// grasp.refill_in_frame(&square, center, rho, &[Contact::frictionless(1, 0.5); 6]).unwrap();
    /// assert!(grasp.refill_in_frame(&square, center, rho, &[bad[1]; 5]).is_err());
    /// assert!(grasp.contacts().is_empty());
    /// ```
    pub fn refill_in_frame(
        &mut self,
        polygon: &Polygon,
        center: Point,
        rho: f64,
        contacts: &[Contact],
    ) -> Result<(), ClosureError> {
        self.center = center;
        self.rho = rho;
        self.demand = None;
        if contacts.len() > INLINE_CONTACTS {
            self.contacts = Placed::EMPTY;
            let placed = contacts
                .iter()
                .enumerate()
                .map(|(index, c)| place(polygon, &center, index, c))
                .collect::<Result<Vec<_>, _>>()?;
            self.contacts = Placed::Heap(placed);
            return Ok(());
        }
        if !matches!(self.contacts, Placed::Inline { .. }) {
            self.contacts = Placed::EMPTY;
        }
        if let Placed::Inline { len, items } = &mut self.contacts {
            *len = 0;
            for (index, (slot, c)) in items.iter_mut().zip(contacts).enumerate() {
                *slot = place(polygon, &center, index, c)?;
            }
            *len = contacts.len();
        }
        Ok(())
    }

    /// The same grasp asked to apply `demand` at every verdict (see [`Demand`]); `None`, or a
    /// zero wrench, asks for closure. Only the hull verdict and the sweeps honour a demand:
    /// epsilon, the paper's test and the forces are defined for closure and ignore it.
    pub fn with_demand(mut self, demand: Option<Demand>) -> Grasp {
        self.demand = demand.filter(|d| d.fx != 0.0 || d.fy != 0.0 || d.mz != 0.0);
        self
    }

    /// The demand, if any.
    pub fn demand(&self) -> Option<Demand> {
        self.demand
    }

    /// The grasp with contact `index` moved to `contact` (same polygon and center).
    pub fn with_contact(
        &self,
        polygon: &Polygon,
        index: usize,
        contact: &Contact,
    ) -> Result<Grasp, ClosureError> {
        let mut g = self.clone();
        g.contacts[index] = place(polygon, &self.center, index, contact)?;
        Ok(g)
    }

    /// Contact `index` with `model` in place of its own, at the same place (its edge as placed,
    /// so no polygon is needed): the mu is checked as [`Grasp::new`] checks it.
    ///
    /// # Panics
    /// If `index` is out of range.
    pub fn with_model(&self, index: usize, model: ContactModel) -> Result<Grasp, ClosureError> {
        if let ContactModel::Frictional { mu } = model {
            if crate::model::check_mu(mu).is_err() {
                return Err(ClosureError::InvalidMu { index, mu });
            }
        }
        let mut g = self.clone();
        g.contacts[index].model = model;
        Ok(g)
    }

    /// Every frictional contact's coefficient set to `mu` in place (a valid `mu` is the
    /// caller's promise: critical friction tries values from `MU_MIN` to `MU_MAX`).
    pub(crate) fn set_friction(&mut self, mu: f64) {
        for c in self.contacts.iter_mut() {
            if c.model.is_frictional() {
                c.model = ContactModel::Frictional { mu };
            }
        }
    }

    /// Moves contact `index` to parameter `s` of its own edge, without validation: the sweeps'
    /// inner loop. `s` outside `(0, 1)` gives a point off the edge; callers keep it inside.
    ///
    /// # Panics
    /// If `index` is out of range.
    pub fn move_contact(&mut self, index: usize, s: f64) {
        let c = &mut self.contacts[index];
        c.s = s;
        c.point = c.edge_start + (c.edge_end - c.edge_start) * s;
        c.r = c.point - self.center;
    }

    /// Whether every contact is on one edge (and there is one at least).
    pub(crate) fn on_one_edge(&self) -> bool {
        let contacts = self.contacts();
        !contacts.is_empty() && contacts.windows(2).all(|p| p[0].edge == p[1].edge)
    }

    /// For each primitive wrench (in the order of
    /// [`primitive_wrenches_about`](Grasp::primitive_wrenches_about), the demand's last), the
    /// first wrench that is the same exact wrench: the same ray of a contact on the same edge at
    /// the same `s`, bit for bit, with the same model (two fingers at one point). A determinant
    /// holding two of one class has two equal columns: it is exactly zero, whatever its float
    /// value, and stays zero under any move that moves both fingers alike.
    pub(crate) fn repeated_wrenches(&self) -> Vec<usize> {
        let contacts = self.contacts();
        let owners: Vec<(usize, usize)> = self.wrench_owners().collect();
        let mut first: Vec<usize> = (0..owners.len())
            .map(|w| {
                let (i, k) = owners[w];
                (0..w)
                    .find(|&v| owners[v].1 == k && contacts[owners[v].0].coincides(&contacts[i]))
                    .unwrap_or(w)
            })
            .collect();
        if self.demand.is_some() {
            first.push(first.len());
        }
        first
    }

    /// Each contact wrench's contact and its place among that contact's wrenches (0 for
    /// `n + mu t` or a frictionless `n`, 1 for `n - mu t`), in the order of
    /// [`primitive_wrenches_about`](Grasp::primitive_wrenches_about) (the demand's, last, is
    /// not among them).
    pub(crate) fn wrench_owners(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        self.contacts()
            .iter()
            .enumerate()
            .flat_map(|(i, c)| (0..c.model.num_primitives()).map(move |k| (i, k)))
    }

    /// The same grasp with every contact that coincides with an earlier one (the same edge, the
    /// same `s` bit for bit, and the same model, or both frictional when `any_mu`) left out;
    /// `None` when none does. Its wrenches are the same set without the repeats, so it has
    /// closure exactly when this grasp has (at every `mu` when `any_mu`: critical friction sets
    /// one `mu` on every frictional contact).
    #[inline]
    pub(crate) fn without_repeats(&self, any_mu: bool) -> Option<Grasp> {
        let contacts = self.contacts();
        // (A cheap look first: on almost every grasp no two contacts share an edge and `s`.)
        let key = |c: &PlacedContact| (c.edge as u64) ^ c.s.to_bits().rotate_left(17);
        let shared = match contacts {
            [a, b] => key(a) == key(b),
            [a, b, c] => {
                let (a, b, c) = (key(a), key(b), key(c));
                a == b || a == c || b == c
            }
            _ => contacts
                .iter()
                .enumerate()
                .any(|(i, c)| contacts[..i].iter().any(|d| key(c) == key(d))),
        };
        // (Equal keys are only a hint: the slow path compares the contacts themselves.)
        if !shared {
            return None;
        }
        self.without_repeats_slow(any_mu)
    }

    /// [`without_repeats`](Grasp::without_repeats) where two contacts share an edge and `s`.
    #[inline(never)]
    fn without_repeats_slow(&self, any_mu: bool) -> Option<Grasp> {
        let contacts = self.contacts();
        let same = |a: &PlacedContact, b: &PlacedContact| {
            a.coincides(b)
                || (any_mu
                    && a.model.is_frictional()
                    && b.model.is_frictional()
                    && a.at_point_of(b))
        };
        let repeated = |i: usize| contacts[..i].iter().any(|d| same(d, &contacts[i]));
        if !(0..contacts.len()).any(repeated) {
            return None;
        }
        let mut g = self.clone();
        let kept: Vec<PlacedContact> = (0..contacts.len())
            .filter(|&i| !repeated(i))
            .map(|i| contacts[i])
            .collect();
        g.contacts = if kept.len() <= INLINE_CONTACTS {
            let mut items = [PlacedContact::UNSET; INLINE_CONTACTS];
            items[..kept.len()].copy_from_slice(&kept);
            Placed::Inline {
                len: kept.len(),
                items,
            }
        } else {
            Placed::Heap(kept)
        };
        Some(g)
    }

    /// The center about which moments are taken.
    pub fn center(&self) -> Point {
        self.center
    }

    /// The characteristic length: torques are divided by it.
    pub fn rho(&self) -> f64 {
        self.rho
    }

    /// The placed contacts, in the order given (finger 1 first).
    pub fn contacts(&self) -> &[PlacedContact] {
        &self.contacts
    }

    /// The primitive wrenches `(f, r x f / rho)` of every contact, in contact order (a
    /// frictional contact gives `n + mu t` then `n - mu t`), without allocating for up to
    /// [`WrenchSet::INLINE`] wrenches. Moments about the grasp's center: what epsilon needs.
    /// Never the [`Demand`]: epsilon and the forces are about the contacts alone.
    pub fn primitive_wrenches(&self) -> WrenchSet {
        self.contact_wrenches_about(&self.center, self.rho)
    }

    /// The primitive wrenches with moments about `origin`, divided by `scale`.
    ///
    /// The closure verdict does not depend on this frame: moving the moment reference maps each
    /// wrench `(f, m)` to `(f, m + d x f)`, a shear of determinant 1, and a positive `scale`
    /// multiplies every 3x3 determinant by a positive number, so every sign the tests read is
    /// the same. Rounding is not: about a center far from the contacts (a polygon with a long
    /// spike) every moment is dominated by one huge lever, so the tests decide in
    /// [`local_frame`](Grasp::local_frame) instead.
    ///
    /// With a [`Demand`] `w`, `-w` follows the contacts' wrenches, in the same frame.
    pub fn primitive_wrenches_about(&self, origin: &Point, scale: f64) -> WrenchSet {
        let mut set = self.contact_wrenches_about(origin, scale);
        if let Some(w) = self.demand_about(origin, scale) {
            set.push(w);
        }
        set
    }

    /// [`primitive_wrenches_about`](Grasp::primitive_wrenches_about) scaled to unit length: what
    /// the full hull test decides on.
    pub fn unit_wrenches_about(&self, origin: &Point, scale: f64) -> WrenchSet {
        self.primitive_wrenches_about(origin, scale).normalized()
    }

    /// [`primitive_wrenches_about`](Grasp::primitive_wrenches_about) into `out`, returning how
    /// many, or `None` (and `out` partly written) when they may not fit (each contact is given
    /// two slots while it is written): the hot path of the hull test, on the stack.
    ///
    /// Branch-free over the contact models: a frictionless contact is written as a frictional
    /// one with `mu = 0` (both forces exactly `n`), and only its first wrench is kept, so a batch
    /// of mixed models costs no mispredicted branch per contact. A demand's wrench is scaled by a
    /// power of two to a length in `[1, 2)` (the cone, and so the verdict, is the same).
    #[inline]
    pub fn primitive_wrenches_into(
        &self,
        origin: &Point,
        scale: f64,
        out: &mut [Wrench],
    ) -> Option<usize> {
        let inv = pow2::reciprocal(scale);
        let mut n = 0;
        for c in self.contacts.iter() {
            let (mu, k) = match c.model {
                ContactModel::Frictional { mu } => (mu, 2),
                ContactModel::Frictionless => (0.0, 1),
            };
            let slots = out.get_mut(n..n + 2)?;
            cone_wrenches(c.point, c.normal, c.tangent, mu, origin, inv, slots);
            n += k;
        }
        if let Some(w) = self.demand_about(origin, scale) {
            // Scaled by a power of two (exactly, and positively: the cone is the same) to the
            // contacts' lengths, so that the fast path's one band fits it too.
            *out.get_mut(n)? = w * pow2::unit_factor(w.norm_squared());
            n += 1;
        }
        Some(n)
    }

    /// The negated demand as a wrench about `origin`, divided by `scale`.
    /// A bound on the rounding of the demand's wrench about `origin` (its moment
    /// `m + (c - o) x f` over `scale`, two products and two sums) relative to its length: 0
    /// without a demand. The hull test's bands add it to the contacts' drift.
    pub(crate) fn demand_drift(&self, origin: &Point, scale: f64) -> f64 {
        self.demand.map_or(0.0, |d| {
            let lever = (self.center.x - origin.x).abs() + (self.center.y - origin.y).abs();
            let force = d.fx.abs() + d.fy.abs();
            let moment = d.mz + cross(&(self.center - origin), &Vector::new(d.fx, d.fy));
            let length = (d.fx * d.fx + d.fy * d.fy).sqrt().max(moment.abs() / scale);
            if length > 0.0 {
                8.0 * EPS * (d.mz.abs() + lever * force) / (scale * length) + 8.0 * EPS
            } else {
                f64::INFINITY
            }
        })
    }

    /// The largest [`point_drift`] of the contacts: how far any float contact point may be from
    /// the exact one.
    pub(crate) fn contact_drift(&self) -> f64 {
        self.contacts
            .iter()
            .map(|c| point_drift(&c.point, &c.edge_start, &c.edge_end))
            .fold(0.0, f64::max)
    }

    fn demand_about(&self, origin: &Point, scale: f64) -> Option<Wrench> {
        self.demand.map(|d| {
            // The moment about `origin` of `(f, m)` given about the center: `m + (c - o) x f`.
            let f = Vector::new(d.fx, d.fy);
            let m = d.mz + cross(&(self.center - origin), &f);
            -Wrench::new(f.x, f.y, m / scale)
        })
    }

    fn contact_wrenches_about(&self, origin: &Point, scale: f64) -> WrenchSet {
        let mut set = WrenchSet::new();
        for c in self.contacts.iter() {
            let r = c.point - origin;
            let (forces, k) = c.primitive_forces();
            for f in &forces[..k] {
                set.push(Wrench::new(f.x, f.y, cross(&r, f) / scale));
            }
        }
        set
    }

    /// The frame the closure tests decide in: moments about the mean of the contact points,
    /// divided by the largest distance from it to a contact (the center and `rho` when the
    /// contacts coincide).
    pub fn local_frame(&self) -> (Point, f64) {
        let n = self.contacts.len().max(1) as f64;
        let origin = Point::from(
            self.contacts
                .iter()
                .fold(Vector::zeros(), |acc, c| acc + c.point.coords)
                / n,
        );
        // One square root: the largest squared distance first (sqrt is monotone and correctly
        // rounded, so this is the largest distance exactly).
        let scale = self
            .contacts
            .iter()
            .map(|c| (c.point - origin).norm_squared())
            .fold(0.0, f64::max)
            .sqrt();
        if scale > 0.0 && scale.is_finite() {
            (origin, scale)
        } else {
            (self.center, self.rho)
        }
    }

    /// The frame of the hull test's fast path, close to [`local_frame`](Grasp::local_frame) and
    /// cheaper: moments about the middle of the contacts' bounding box, divided by the smallest
    /// power of two `2^k` above the largest distance `d` from it to a contact (`d < 2^k <= 2 d`),
    /// so that every moment over the scale is within its force's length (the center and `rho`
    /// when the contacts coincide, or when `2^k` would leave the normal range of `f64`).
    ///
    /// The box's middle needs no division and is the same point whatever the order of the
    /// contacts; the scale needs no square root (its exponent is read off the squared
    /// distance's), and dividing by it is exact.
    #[inline]
    pub(crate) fn fast_frame(&self) -> (Point, f64) {
        fast_frame_of(
            self.contacts.iter().map(|c| c.point),
            (self.center, self.rho),
        )
    }
}

/// Unit roundoff of `f64`.
const EPS: f64 = f64::EPSILON / 2.0;

/// A bound on how far the float point `p` of a contact on the edge from `a` to `b` is from the
/// exact `a + s (b - a)`: one rounded difference, product and sum, each within `eps` of its
/// result, so within `4 eps (|p|_1 + |b - a|_1)` in all (a margin over `3 eps`).
#[inline]
pub(crate) fn point_drift(p: &Point, a: &Point, b: &Point) -> f64 {
    4.0 * EPS * (p.x.abs() + p.y.abs() + (b.x - a.x).abs() + (b.y - a.y).abs())
}

/// The frame of [`Grasp::fast_frame`] for contacts at `points`, `fallback` (the center and
/// `rho`) when there are none, they coincide, or the scale would leave the normal range.
#[inline]
pub(crate) fn fast_frame_of(
    points: impl Iterator<Item = Point> + Clone,
    fallback: (Point, f64),
) -> (Point, f64) {
    let mut all = points.clone();
    let Some(first) = all.next() else {
        return fallback;
    };
    let (mut lo, mut hi) = (first, first);
    for p in all {
        lo = lo.inf(&p);
        hi = hi.sup(&p);
    }
    let origin = Point::from((lo.coords + hi.coords) * 0.5);
    // A plain comparison: it skips a NaN as `f64::max` does, in one instruction, not three.
    let mut far = 0.0;
    for p in points {
        let d = (p - origin).norm_squared();
        if d > far {
            far = d;
        }
    }
    match pow2::above_sqrt(far) {
        Some(scale) => (origin, scale),
        None => fallback,
    }
}

/// The two edges `n + mu t`, `n - mu t` of a contact's friction cone at `point` as wrenches with
/// moments about `origin` times `inv` (both exactly `n` when `mu` is 0): the hull test's fast
/// path, written into `slots[0]` and `slots[1]`.
#[inline]
pub(crate) fn cone_wrenches(
    point: Point,
    normal: Vector,
    tangent: Vector,
    mu: f64,
    origin: &Point,
    inv: f64,
    slots: &mut [Wrench],
) {
    let r = point - origin;
    let (a, b) = (normal + tangent * mu, normal - tangent * mu);
    slots[0] = Wrench::new(a.x, a.y, cross(&r, &a) * inv);
    slots[1] = Wrench::new(b.x, b.y, cross(&r, &b) * inv);
}

fn place(
    polygon: &Polygon,
    center: &Point,
    index: usize,
    c: &Contact,
) -> Result<PlacedContact, ClosureError> {
    let at = |source| ClosureError::Contact { index, source };
    let edge = polygon.edge(c.edge).map_err(at)?;
    check_parameter(c.s).map_err(at)?;
    if let ContactModel::Frictional { mu } = c.model {
        if crate::model::check_mu(mu).is_err() {
            return Err(ClosureError::InvalidMu { index, mu });
        }
    }
    let point = edge.point_at(c.s);
    Ok(PlacedContact {
        edge: c.edge,
        s: c.s,
        model: c.model,
        point,
        normal: edge.normal,
        tangent: edge.tangent,
        r: point - center,
        edge_start: edge.a,
        edge_end: edge.b,
    })
}
