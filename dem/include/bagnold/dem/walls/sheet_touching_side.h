#pragma once
// The side of a two-sided sheet (a rectangle, a mesh triangle's plane, a cone wall: walls/
// rigid_wall_touches.h, walls/rigid_cone_touches.h) from which a rigid body touches its face: the
// side of its centre where the centre is over the face or where nothing touches over the face from
// there; elsewhere the side of the body at the face's edge (or rim) nearest to its centre
// (shapes::side_across_edge). A body whose centre is beyond a free edge may reach over the face from
// either side: a rod leaning over the edge of an opening, its centre already below the face's
// level, reaches over the face from above and is held by the edge; seen from its centre's side it
// would touch as deep as the part of it above the face, and be pushed through the sheet.
//
// One rule for every sheet, the sheet's own parts passed in: over(x), whether the point x lies over
// the face (its foot on the face); contacts_from(side, f), which calls f(feature, contact) for each
// contact of the body with the face seen from `side` (+1 the sheet's normal, -1 the other), every
// kind of contact the sheet makes there; edge_side(), the side (+1, -1) of the body at the nearest
// edge, 0 for a tie or where there is no edge (a cone's apex). Returns the side, +1 or -1.
#include "bagnold/dem/shapes/shape_contact.h"
#include "bagnold/dem/vec3.h"

namespace bagnold::dem {

template <class Over, class ContactsFrom, class EdgeSide>
double sheet_touching_side(const Vec3& centre, double centre_side, Over&& over, ContactsFrom&& contacts_from,
                           EdgeSide&& edge_side) {
  if (over(centre)) return centre_side;
  bool touches_over_face = false;
  contacts_from(centre_side, [&](auto, const shapes::ShapeContact& c) {
    touches_over_face = touches_over_face || over(c.point);
  });
  if (!touches_over_face) return centre_side;
  const double side = edge_side();
  return side == 0.0 ? centre_side : side;
}

}  // namespace bagnold::dem
