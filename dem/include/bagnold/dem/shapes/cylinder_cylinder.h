#pragma once
// Contact between two flat-ended cylinders (rods or disks), every contact type of Kodam et al.
// (Chem. Eng. J. 164:383, 2010): face-face, face-edge, edge-edge, side-side (parallel and skew),
// side-face, side-edge.
//
// Method. For convex bodies the penetration depth (the shortest translation of i that separates the
// pair) and, when apart, minus the distance, are both
//     overlap = min over unit m of  G(m) = h_i(-m) + h_j(m),
// the support function of the Minkowski difference j - i, and the minimiser m is the contact normal
// (from j to i). For cylinders h is closed form (cylinder_geometry.h), so G is explicit:
//     G(m) = -m.(c_i - c_j) + h_i |m.a_i| + r_i |P_i m| + h_j |m.a_j| + r_j |P_j m|,
// with P the projector across an axis. G is smooth except on the great circles m.a = 0 (where a side
// carries the contact), at m = +-a (a face carries it) and where they cross; the contact type is the
// stratum that holds the minimiser. The global minimum is taken over:
//   * the points m = +-a_i, +-a_j, +-(a_i x a_j)/|a_i x a_j| (face-X contacts, skew side-side): exact;
//   * the two great circles (side-edge, side-side parallel): 96 samples, then golden-section search
//     on the three best sampled minima, to 1e-13 rad;
//   * the smooth interior (edge-edge): Riemannian Newton on the sphere with the exact gradient and
//     Hessian of G from the six best of 66 starting directions and from 8 points around the best
//     stratum minimiser, to |grad G| < 1e-13 of the size.
// Accuracy: exact (to round-off) where the minimiser is one of the isolated points; to round-off in
// G and ~1e-10 in m on the circles and in the interior, provided the sampling brackets the global
// minimum (tested against a dense brute-force search over directions on random poses). Known
// limitation: on 20000 random poses one separated edge-edge pair lands 2.4e-7 (relative 2e-6) above
// its global minimum, because Newton started next to the nearby face direction stalls.
//
// The contact point is the centroid of the overlap of the two features (disk, segment or point)
// extreme along the normal, seen along the normal, at mid-depth: the lens centroid for face-face, the
// middle of the chord for side-face, the middle of the common part for parallel sides.
//
// Cost: the global search takes about 0.15 ms per pair, so a simulation uses it only to start
// tracking a pair; from then on track_cylinder_contact below follows the minimiser from step to step
// (measured costs in unit_cylinder_contact_tracking and studies/performance/shapes_benchmark.sh).
#include "bagnold/dem/shapes/shape_contact.h"
#include "bagnold/dem/shapes/shapes.h"

namespace bagnold::dem::shapes {

// Global search (above).
ShapeContact cylinder_cylinder_contact(const Cylinder& i, const Cylinder& j);

// Warm start from the minimiser `previous` of a nearby pose (the previous time step). The minimiser
// moves continuously with the poses except where two local minima of G exchange order, so a local
// search from it suffices: the isolated points (exact and cheap) are always evaluated, each side
// circle is searched by Newton from the point nearest to `previous`, and the smooth interior by
// Newton from `previous`. Any direction found gives an upper bound of the overlap: a warm start can
// overestimate an overlap (a missed exchange of minima), never underestimate it.
ShapeContact cylinder_cylinder_contact(const Cylinder& i, const Cylinder& j, const Vec3& previous);

// The narrow phase of the pair loop, with cylinder_tracking_state_size doubles of per-pair state: the
// last minimising (or separating) direction and the stratum of G it lies on (interior, a side circle,
// an isolated point, or "only a separating witness"); all zero for a pair not yet seen.
//   1. rejections: G(m) < 0 at the stored direction; the bounding spherocylinders apart (segment-
//      segment distance above r_i + r_j); G(m) < 0 along their closest-point line, the centre line
//      or either axis: each proves separation;
//   2. otherwise the certified local search (cylinder_contact_tracking.cpp): Newton within the stored
//      stratum and the isolated points, each local minimum checked by its closed-form optimality
//      condition; the warm-started search above when nothing certifies (the minimiser changed kind).
//      A pair without a stored minimiser starts from the best of the directions of step 1, and its
//      certified local minimum is kept as the minimiser, whether apart or touching; only a pair
//      whose local search certifies nothing goes to the global search;
//   3. a warm overlap beyond 2% of the smallest body dimension (more than a resolved contact
//      reaches) is re-checked by the global search, which removes the one failure mode of step 2
//      (a local minimum of G above the global one: the overlap overestimated). Off with
//      `recheck_deep = false`, for callers whose overlaps are deep by design and for whom an
//      overestimate is harmless (the packing's relaxation, rigid_packing.cpp: a compression step leaves the contacts of
//      long rods up to 1.2% of their length deep, and the global search, ~0.15 ms, ran for each at
//      every step until the relaxation brought it below 2%).
// A pair that is separated by step 1 reports touching = false with overlap = G(witness), an upper
// bound of minus the gap.
inline constexpr int cylinder_tracking_state_size = 4;

// The stratum of G holding the stored direction (state[3]): `witness` is a separating direction that
// is not known to minimise G; `point` a face normal or the common perpendicular of the axes.
enum class CylinderStratum : int { witness = 0, interior = 1, side_circle_i = 2, side_circle_j = 3, point = 4 };
ShapeContact track_cylinder_contact(const Cylinder& i, const Cylinder& j, double* state, bool recheck_deep = true);

// Whether the two cylinders overlap (the minimum of G is positive), for placing bodies: alternating
// projections onto the two bodies find a common point, which proves it, or a separating axis, which
// disproves it; the few pairs left undecided after 20 rounds (bodies barely touching) go to
// track_cylinder_contact and its global search.
bool cylinders_intersect(const Cylinder& i, const Cylinder& j);

}  // namespace bagnold::dem::shapes
