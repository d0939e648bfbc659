#include "bagnold/dem/lees_edwards_box.h"

#include <stdexcept>

namespace bagnold::dem {

LeesEdwardsBox::LeesEdwardsBox(const Vec3& lengths, double shear_rate)
    : length_(lengths), shear_rate_(shear_rate) {
  if (!(lengths.x > 0 && lengths.y > 0 && lengths.z > 0))
    throw std::invalid_argument("LeesEdwardsBox: box lengths must be positive");
  update_derived();
}

void LeesEdwardsBox::update_derived() {
  half_ = 0.5 * length_;
  inverse_ = {1.0 / length_.x, 1.0 / length_.y, 1.0 / length_.z};
}

void LeesEdwardsBox::advance(double dt) {
  offset_ += shear_rate_ * length_.y * dt;
  offset_ -= length_.x * std::floor(offset_ * inverse_.x);
  strain_ += shear_rate_ * dt;
}

void LeesEdwardsBox::scale_height(double scale) {
  length_.y *= scale;
  update_derived();
}


}  // namespace bagnold::dem
