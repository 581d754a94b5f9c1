//! The polygons a thread validated last, so that a batch of grasps on a few parts validates each
//! part once.

use crate::geometry::{GeometryError, Polygon};

/// How many validated polygons each thread remembers.
const POLYGON_CACHE: usize = 16;

thread_local! {
    /// The polygons this thread validated last, most recent first, by their exact coordinates.
    static POLYGONS: std::cell::RefCell<Vec<(Vec<[f64; 2]>, Polygon)>> =
        const { std::cell::RefCell::new(Vec::new()) };
}

/// [`Polygon::numbered_as_given`], remembering the last [`POLYGON_CACHE`] polygons validated on this
/// thread: a batch of grasps on a few parts validates each part once, not once per line (the
/// validation, an `O(n log n)` sweep with exact predicates and the centroid, was a tenth of a
/// batch line's time). Coordinates are compared bit for bit, so a hit is the very same input;
/// errors are not remembered.
pub(super) fn validated_polygon(coords: &[[f64; 2]]) -> Result<Polygon, GeometryError> {
    let same = |a: &[[f64; 2]]| {
        a.len() == coords.len()
            && a.iter()
                .zip(coords)
                .all(|(p, q)| p[0].to_bits() == q[0].to_bits() && p[1].to_bits() == q[1].to_bits())
    };
    if let Some(p) = POLYGONS.with_borrow_mut(|cache| recall(cache, |c| same(c))) {
        return Ok(p);
    }
    let polygon = Polygon::numbered_as_given(coords)?;
    POLYGONS.with_borrow_mut(|cache| remember(cache, coords.to_vec(), &polygon));
    Ok(polygon)
}

/// The polygon of the first entry whose key `is` the one sought, moved to the front (most
/// recent first).
fn recall<K>(cache: &mut Vec<(K, Polygon)>, is: impl Fn(&K) -> bool) -> Option<Polygon> {
    let at = cache.iter().position(|(k, _)| is(k))?;
    if at > 0 {
        let entry = cache.remove(at);
        cache.insert(0, entry);
    }
    Some(cache[0].1.clone())
}

/// `polygon` remembered under `key`, at the front, the oldest entry dropped beyond
/// [`POLYGON_CACHE`].
fn remember<K>(cache: &mut Vec<(K, Polygon)>, key: K, polygon: &Polygon) {
    cache.truncate(POLYGON_CACHE - 1);
    cache.insert(0, (key, polygon.clone()));
}

thread_local! {
    /// The polygons this thread validated last, most recent first, by their vertices' JSON text.
    static TEXTS: std::cell::RefCell<Vec<(String, Polygon)>> =
        const { std::cell::RefCell::new(Vec::new()) };
}

/// [`validated_polygon`] of the vertices whose JSON text is `text`, remembered by that text: a
/// hit reads no number (parsing the vertices' numbers was a fifth of a batch line's time on a
/// hexagon, under `perf`). `None` when the text is not a list of coordinate pairs (the caller's
/// own parse then words the error); errors of a valid list are returned, not remembered.
pub(super) fn validated_polygon_text(text: &str) -> Option<Result<Polygon, GeometryError>> {
    if let Some(p) = TEXTS.with_borrow_mut(|cache| recall(cache, |t| t == text)) {
        return Some(Ok(p));
    }
    let coords: Vec<[f64; 2]> = serde_json::from_str(text).ok()?;
    let polygon = validated_polygon(&coords);
    if let Ok(p) = &polygon {
        TEXTS.with_borrow_mut(|cache| remember(cache, text.to_owned(), p));
    }
    Some(polygon)
}
