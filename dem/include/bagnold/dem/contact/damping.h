#pragma once
// Normal damping with a velocity-independent coefficient of restitution.
//
// The dashpot coefficient is eta_n = alpha sqrt(m* S_n). For a linear spring S_n is constant, and for
// Hertz S_n ~ delta^(1/2), so eta_n ~ delta^(1/4) (the Tsuji et al. 1992 form). Both make the
// equation of motion of a head-on impact scale-free, so the restitution coefficient e depends on alpha
// alone, not on the impact velocity; alpha(e) is found by solving that equation (restitution.h).
#include <cmath>

#include "bagnold/dem/contact/geometry.h"

namespace bagnold::dem::contact {

struct RestitutionDamping {
  double alpha;  // dimensionless damping coefficient alpha(e); 0 for e = 1

  double coefficient(const ContactGeometry& g, const NormalResponse& n) const {
    return alpha * std::sqrt(g.m_eff * n.stiffness);
  }
};

}  // namespace bagnold::dem::contact
