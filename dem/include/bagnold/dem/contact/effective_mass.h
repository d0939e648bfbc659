#pragma once
// Reduced mass of a two-body contact, m* = m_i m_j / (m_i + m_j), where either body may be
// immovable (infinite mass: a fixed particle or a wall). The product form gives inf/inf = NaN
// there; the limit is the other body's mass, as in LAMMPS's treatment of frozen particles.
#include <cmath>

namespace bagnold::dem::contact {

inline double effective_mass(double mi, double mj) {
  if (std::isinf(mj)) return mi;
  if (std::isinf(mi)) return mj;
  return mi * mj / (mi + mj);
}

}  // namespace bagnold::dem::contact
