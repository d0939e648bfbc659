#pragma once
// Periodic box with Lees-Edwards (sliding brick) boundaries for simple shear u_x = shear_rate * (y - L_y/2).
//
// The periodic image of the box above (y + L_y) is displaced by +offset in x and moves with +shear_rate*L_y
// in x-velocity; the one below by -offset and -shear_rate*L_y. The offset grows as shear_rate*L_y*t and is
// kept modulo L_x: the sliding-brick picture is unchanged by a shift of one box length, and keeping it
// bounded keeps the minimum-image arithmetic exact in long runs (no growing tilt, no flip needed).
#include <cmath>

#include "bagnold/dem/vec3.h"

namespace bagnold::dem {

// Displacement x_i - x_j between the nearest images and the velocity correction that goes with it.
struct MinimumImage {
  Vec3 dx;               // x_i - (image of x_j), m
  double velocity_shift; // add to (v_i - v_j).x: minus the x-velocity of the image of j relative to j, m/s
};

class LeesEdwardsBox {
 public:
  LeesEdwardsBox() = default;
  LeesEdwardsBox(const Vec3& lengths, double shear_rate);

  const Vec3& lengths() const { return length_; }
  double volume() const { return length_.x * length_.y * length_.z; }
  double shear_rate() const { return shear_rate_; }
  double offset() const { return offset_; }        // current image displacement in x, in [0, L_x)
  double strain() const { return strain_; }        // accumulated shear strain shear_rate * t

  // Mean streaming velocity of the imposed shear at height y.
  double mean_velocity_x(double y) const { return shear_rate_ * (y - 0.5 * length_.y); }

  // Advances the image offset by one time step.
  void advance(double dt);

  // Changes L_y by the factor `scale` (the pressure servo), y positions scaled about the box centre by
  // the caller. The image velocity shear_rate*L_y follows L_y.
  void scale_height(double scale);

  // Resumes the sliding motion at a checkpoint's offset and strain.
  void set_offset_and_strain(double offset, double strain) { offset_ = offset; strain_ = strain; }

  // Nearest-image displacement between positions inside the primary box (requires every box
  // length > 2 * interaction range, checked when the neighbour list is built).
  MinimumImage minimum_image(const Vec3& xi, const Vec3& xj) const {
    Vec3 d = xi - xj;
    double dv = 0.0;
    if (d.y > half_.y) {          // j's image above i is nearer: shifted by +L_y, +offset, +shear_rate*L_y
      d.y -= length_.y;
      d.x -= offset_;
      dv = -shear_rate_ * length_.y;
    } else if (d.y < -half_.y) {
      d.y += length_.y;
      d.x += offset_;
      dv = shear_rate_ * length_.y;
    }
    d.x -= length_.x * std::nearbyint(d.x * inverse_.x);
    d.z -= length_.z * std::nearbyint(d.z * inverse_.z);
    return {d, dv};
  }

  // Maps a particle that left the primary box back into it, applying the Lees-Edwards shift of
  // position and velocity when it crosses a y face. Returns true when it crossed a y face.
  bool wrap(Vec3& x, Vec3& v) const;  // inline below: called per particle per step

 private:
  void update_derived();

  Vec3 length_{1, 1, 1}, half_{0.5, 0.5, 0.5}, inverse_{1, 1, 1};
  double shear_rate_ = 0.0;
  double offset_ = 0.0;
  double strain_ = 0.0;
};

inline bool LeesEdwardsBox::wrap(Vec3& x, Vec3& v) const {
  bool crossed = false;
  if (x.y >= length_.y) {         // left through the top: re-enter at the bottom, from the image below
    x.y -= length_.y;
    x.x -= offset_;
    v.x -= shear_rate_ * length_.y;
    crossed = true;
  } else if (x.y < 0.0) {
    x.y += length_.y;
    x.x += offset_;
    v.x += shear_rate_ * length_.y;
    crossed = true;
  }
  x.x -= length_.x * std::floor(x.x * inverse_.x);
  x.z -= length_.z * std::floor(x.z * inverse_.z);
  // floor() of a value a rounding error below L maps to L itself: fold it back.
  if (x.x >= length_.x) x.x -= length_.x;
  if (x.z >= length_.z) x.z -= length_.z;
  if (x.y >= length_.y) x.y -= length_.y;
  return crossed;
}

}  // namespace bagnold::dem
