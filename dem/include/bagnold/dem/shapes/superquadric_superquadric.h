#pragma once
// Superquadric-superquadric contact by the midway point of Podlozhnyuk, Pirker and Kloss 2017
// (Comp. Part. Mech. 4:101), here on the gauge functions of the two bodies.
//
// Each body is described by its gauge g(x) = (|u/a|^n + |v/b|^n + |w/c|^n)^(1/n), (u, v, w) = the
// body-frame coordinates of x - centre: g < 1 inside, g = 1 on the surface, and g is convex and
// homogeneous of degree one, so that its level sets are the body scaled about its centre. (The
// paper iterates on |x/a|^n + ... - 1 itself; the n-th root keeps the Newton iteration's scale
// independent of the blockiness.) The midway point X minimises max(g_i, g_j): the two bodies,
// scaled about their centres by the common factor mu = g_i(X) = g_j(X), just touch at X, so the
// bodies overlap exactly when mu < 1. At X the gradients are anti-parallel, which with the equal
// values gives four equations in X and lambda > 0,
//   grad g_i(X) + lambda grad g_j(X) = 0,     g_i(X) - g_j(X) = 0,
// solved by Newton's method (a bordered 4x4 system with the Hessians of both gauges), warm-started
// from the previous step's X and lambda kept in the pair's state. The normal n (from j to i) is
// -grad g_i / |grad g_i| at X; the surfaces are met on the line X + t n by a one-dimensional Newton
// search each, P_i = X - s_i n and P_j = X + s_j n, and the overlap is s_i + s_j, the contact point
// the middle (P_i + P_j) / 2. For two spheres this is exactly the sphere-sphere contact. When the
// bodies are apart (mu > 1) the reported gap is an estimate: the parts of the rays from the centres
// through X outside the bodies, (1 - 1/mu) (|X - c_i| + |X - c_j|).
//
// What the overlap and normal are. They are the midway point's, not the shortest translation's
// (the minimum over directions m of the support sum h_i(-m) + h_j(m), which the exact narrow
// phases of the other shapes return): the normal is the common normal of the bodies scaled about
// their centres, the overlap the chord through X. They agree for two spheres and as the overlap
// vanishes; at finite overlap they differ, most where the faces flatten (a small overlap of nearly
// flat faces turns the shortest translation's normal far), and the chord is shorter than the depth
// along the normal when the deepest points lie off the line through X (tilted faces). Measured on
// 1e5 random poses at overlaps up to 2% of the sum of the bounding radii, axis ratios 0.5 to 3
// (validation_pair_contacts_brute_force): normals up to 0.046 rad apart and overlaps up to 1.8%
// where n <= 4, up to 0.128 rad and 5.9% where 4 < n <= 10. The solve itself is exact to its
// tolerance on those poses: since every plane bound m.(c_i - c_j) / (h_i(m) + h_j(m)) is below
// every max(g_i, g_j) (weak duality), the reported X and normal close that gap to 6e-11.
//
// Most pairs the broad phase passes on are apart, and two checks prove it without iteration
// (superquadric_superquadric_contact, before the midway point is sought): a pair apart at its last
// solve is still apart while the tangent plane at its previous X separates the bodies, which their
// support functions, the dual norms of the gauges, decide exactly in closed form; and bodies whose
// oriented bounding boxes are disjoint (oriented_boxes.h) are apart. Such pairs keep their warm
// start and are reported with the gap not computed (overlap -0).
// The Hertz radius comes from the two surfaces' curvature tensors P H P / |grad g| (P the
// tangential projector), as for the other shapes (contact_curvature.h).
//
// Failure mode. As n grows the faces flatten: the gauge's Hessian vanishes across a face (for
// n > 2 its curvature at the face centre is zero), so for two faces nearly parallel the midway
// point is determined ever more weakly and Newton's iteration converges slowly or not at all. We
// regularise the step (Levenberg-Marquardt, scaled to the gradients), backtrack on the residual,
// and fall back, for new contacts and when the warm start fails, to a slower bracketed search that
// cannot run away (a convex minimisation inside a regula falsi, superquadric_superquadric.cpp).
// When that fails too the contact is reported as not converged: ShapeContact::converged = false, with no
// force (touching = false), so that the caller counts it and reports it rather than applying a
// force from an unconverged point. Tested to n = 10 (SuperquadricContact tests); beyond, check
// the failure count the run reports.
#include "bagnold/dem/shapes/shape_contact.h"
#include "bagnold/dem/shapes/shapes.h"

namespace bagnold::dem::shapes {

// The pair's state: X - centre_i in i's body frame (3), and lambda (0: no previous point).
inline constexpr int superquadric_state_size = 4;

ShapeContact superquadric_superquadric_contact(const Superquadric& i, const Superquadric& j, double* state);

// The clearance of the tangent plane of i at the midway point kept in `state`: the gap between the
// two bodies' extents along its normal, a lower bound of their distance where it is positive;
// -infinity where the state holds no point. What the separation margins of the pair loop keep for
// a pair proven apart (rigid/separation_margins.h).
double superquadric_plane_clearance(const Superquadric& i, const Superquadric& j, const double* state);

// The midway-point solve alone, without the separation checks: what the contact above computes for
// a pair it cannot prove apart (and the reference its checks are tested against).
ShapeContact superquadric_midway_contact(const Superquadric& i, const Superquadric& j, double* state);

}  // namespace bagnold::dem::shapes
