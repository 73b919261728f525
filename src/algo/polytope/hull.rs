//! The polytope of 2 or 3 dimensions cut out by two-sided slabs `lo_i <= a_i . x <= hi_i`:
//! its vertices (every pair or triple of bounding planes meeting inside all the others), its
//! facets with the slab and side that bound each, their areas, and the polytope's measure.
//! Exact enumeration: with n slabs there are at most C(n, 3) 8 candidate vertices, a few
//! hundred for a 7-joint arm, so no LP or incremental hull is needed.

/// A slab: `lo <= normal . x <= hi`, with `normal` of unit length.
#[derive(Debug, Clone, Copy)]
pub struct Slab {
    /// Unit normal (the third entry 0 in the plane).
    pub normal: [f64; 3],
    /// The lower bound of `normal . x`.
    pub lo: f64,
    /// The upper bound.
    pub hi: f64,
}

/// Which side of a slab a facet lies on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Bound {
    /// `normal . x = hi`: outward normal `+normal`.
    Upper,
    /// `normal . x = lo`: outward normal `-normal`.
    Lower,
}

/// A facet: the slab (index into the input) and side it lies on, its outward unit normal
/// and offset (`normal . x = offset` on it), and its vertices, counter-clockwise seen from
/// outside (in the plane: the edge's two ends in counter-clockwise order around the polygon).
#[derive(Debug, Clone)]
pub struct Facet {
    /// The slab.
    pub slab: usize,
    /// Its side.
    pub bound: Bound,
    /// Outward unit normal.
    pub normal: [f64; 3],
    /// `normal . x = offset` on the facet: the plane's signed distance from the origin.
    pub offset: f64,
    /// Indices into the vertices.
    pub vertices: Vec<usize>,
}

/// The bounded polytope: vertices (counter-clockwise in the plane) and facets.
#[derive(Debug, Clone)]
pub struct Hull {
    /// Vertices.
    pub vertices: Vec<[f64; 3]>,
    /// Facets in slab order, upper before lower.
    pub facets: Vec<Facet>,
    /// Area (2 dimensions) or volume (3).
    pub measure: f64,
}

fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn sub(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// Below this, planes count as parallel (the sine of the angle between them, cubed in 3-D).
const PARALLEL: f64 = 1e-12;

/// The hull of `slabs` in `dim` (2 or 3) dimensions, `tol` the distance within which a point
/// lies on a plane (and two vertices are one). None when no point satisfies every slab.
pub fn hull(slabs: &[Slab], dim: usize, tol: f64) -> Option<Hull> {
    let inside = |x: &[f64; 3]| {
        slabs.iter().all(|s| {
            let v = dot(&s.normal, x);
            v >= s.lo - tol && v <= s.hi + tol
        })
    };
    let mut vertices: Vec<[f64; 3]> = Vec::new();
    let mut add = |x: [f64; 3]| {
        if inside(&x)
            && !vertices
                .iter()
                .any(|v| (0..3).all(|k| (v[k] - x[k]).abs() <= tol))
        {
            vertices.push(x);
        }
    };
    let n = slabs.len();
    if dim == 2 {
        for i in 0..n {
            for j in i + 1..n {
                let (a, b) = (&slabs[i].normal, &slabs[j].normal);
                let det = a[0] * b[1] - a[1] * b[0];
                if det.abs() <= PARALLEL {
                    continue;
                }
                for ci in [slabs[i].lo, slabs[i].hi] {
                    for cj in [slabs[j].lo, slabs[j].hi] {
                        add([(ci * b[1] - cj * a[1]) / det, (a[0] * cj - b[0] * ci) / det, 0.0]);
                    }
                }
            }
        }
    } else {
        for i in 0..n {
            for j in i + 1..n {
                let ij = cross(&slabs[i].normal, &slabs[j].normal);
                for k in j + 1..n {
                    let det = dot(&ij, &slabs[k].normal);
                    if det.abs() <= PARALLEL {
                        continue;
                    }
                    let jk = cross(&slabs[j].normal, &slabs[k].normal);
                    let ki = cross(&slabs[k].normal, &slabs[i].normal);
                    for ci in [slabs[i].lo, slabs[i].hi] {
                        for cj in [slabs[j].lo, slabs[j].hi] {
                            for ck in [slabs[k].lo, slabs[k].hi] {
                                add(std::array::from_fn(|m| {
                                    (ci * jk[m] + cj * ki[m] + ck * ij[m]) / det
                                }));
                            }
                        }
                    }
                }
            }
        }
    }
    if vertices.is_empty() {
        return None;
    }
    Some(if dim == 2 {
        polygon(slabs, vertices, tol)
    } else {
        polyhedron(slabs, vertices, tol)
    })
}

/// The centroid of `points` picked from `all`.
fn centroid(all: &[[f64; 3]], points: &[usize]) -> [f64; 3] {
    let mut c = [0.0; 3];
    for &p in points {
        for k in 0..3 {
            c[k] += all[p][k] / points.len() as f64;
        }
    }
    c
}

/// The facets of one side of each slab that hold at least `min` of the vertices, each
/// vertex set once (the lower slab index kept where two planes coincide).
fn facets(slabs: &[Slab], vertices: &[[f64; 3]], tol: f64, min: usize) -> Vec<Facet> {
    let mut out: Vec<Facet> = Vec::new();
    for (i, s) in slabs.iter().enumerate() {
        for bound in [Bound::Upper, Bound::Lower] {
            let (sign, offset) = match bound {
                Bound::Upper => (1.0, s.hi),
                Bound::Lower => (-1.0, -s.lo),
            };
            let normal = s.normal.map(|v| sign * v);
            let on: Vec<usize> = (0..vertices.len())
                .filter(|&v| (dot(&normal, &vertices[v]) - offset).abs() <= tol)
                .collect();
            if on.len() < min {
                continue;
            }
            let mut sorted = on.clone();
            sorted.sort_unstable();
            if out.iter().any(|f| {
                let mut other = f.vertices.clone();
                other.sort_unstable();
                other == sorted
            }) {
                continue;
            }
            out.push(Facet {
                slab: i,
                bound,
                normal,
                offset,
                vertices: on,
            });
        }
    }
    out
}

/// Sorts `points` counter-clockwise about their centroid as seen from the side `normal`
/// points to.
fn order_around(all: &[[f64; 3]], points: &mut [usize], normal: &[f64; 3]) {
    let c = centroid(all, points);
    // Any unit vector across the normal, then its partner: (u, w, normal) right-handed.
    let pick = if normal[0].abs() < 0.9 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let u = cross(&pick, normal);
    let w = cross(normal, &u);
    let angle = |p: usize| {
        let d = sub(&all[p], &c);
        dot(&d, &w).atan2(dot(&d, &u))
    };
    points.sort_by(|&a, &b| angle(a).total_cmp(&angle(b)));
}

fn polygon(slabs: &[Slab], mut vertices: Vec<[f64; 3]>, tol: f64) -> Hull {
    let mut order: Vec<usize> = (0..vertices.len()).collect();
    order_around(&vertices, &mut order, &[0.0, 0.0, 1.0]);
    vertices = order.iter().map(|&k| vertices[k]).collect();
    let n = vertices.len();
    let measure = 0.5
        * (0..n)
            .map(|k| {
                let (a, b) = (&vertices[k], &vertices[(k + 1) % n]);
                a[0] * b[1] - b[0] * a[1]
            })
            .sum::<f64>();
    let mut facets = facets(slabs, &vertices, tol, 2);
    for f in &mut facets {
        // An edge's ends are neighbours on the polygon: from the first to the second is
        // counter-clockwise.
        if let [a, b] = f.vertices[..] {
            if (a + 1) % n != b {
                f.vertices = vec![b, a];
            }
        }
    }
    facets.retain(|f| f.vertices.len() == 2);
    Hull {
        vertices,
        facets,
        measure,
    }
}

fn polyhedron(slabs: &[Slab], vertices: Vec<[f64; 3]>, tol: f64) -> Hull {
    let mut facets = facets(slabs, &vertices, tol, 3);
    let mut measure = 0.0;
    facets.retain_mut(|f| {
        order_around(&vertices, &mut f.vertices, &f.normal);
        // The facet's area from a fan of triangles; a plane that meets the polytope along
        // an edge (collinear vertices) has none and is no facet.
        let p0 = vertices[f.vertices[0]];
        let mut twice_area = [0.0; 3];
        for w in f.vertices[1..].windows(2) {
            let c = cross(&sub(&vertices[w[0]], &p0), &sub(&vertices[w[1]], &p0));
            (0..3).for_each(|k| twice_area[k] += c[k]);
        }
        let area = 0.5 * dot(&twice_area, &f.normal);
        measure += f.offset * area / 3.0;
        area > tol * tol
    });
    Hull {
        vertices,
        facets,
        measure,
    }
}
