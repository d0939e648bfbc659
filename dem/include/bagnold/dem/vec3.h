#pragma once
// A 3-vector of doubles for the DEM inner loops: a plain aggregate the compiler keeps in registers.
#include <cmath>

namespace bagnold::dem {

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;

  constexpr Vec3& operator+=(const Vec3& o) { x += o.x; y += o.y; z += o.z; return *this; }
  constexpr Vec3& operator-=(const Vec3& o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
  constexpr Vec3& operator*=(double s) { x *= s; y *= s; z *= s; return *this; }
  constexpr double operator[](int k) const { return k == 0 ? x : (k == 1 ? y : z); }
};

constexpr Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
constexpr Vec3 operator*(double s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
constexpr Vec3 operator*(const Vec3& a, double s) { return {s * a.x, s * a.y, s * a.z}; }
constexpr double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
constexpr double norm2(const Vec3& a) { return dot(a, a); }
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

// Symmetric or general 3x3 tensor, row-major, for stresses and fabric.
struct Tensor3 {
  double a[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  constexpr Tensor3& operator+=(const Tensor3& o) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) a[i][j] += o.a[i][j];
    return *this;
  }
  constexpr Tensor3& operator*=(double s) {
    for (auto& row : a)
      for (double& v : row) v *= s;
    return *this;
  }
  // this += u (x) v
  constexpr void add_outer(const Vec3& u, const Vec3& v) {
    a[0][0] += u.x * v.x; a[0][1] += u.x * v.y; a[0][2] += u.x * v.z;
    a[1][0] += u.y * v.x; a[1][1] += u.y * v.y; a[1][2] += u.y * v.z;
    a[2][0] += u.z * v.x; a[2][1] += u.z * v.y; a[2][2] += u.z * v.z;
  }
  constexpr double trace() const { return a[0][0] + a[1][1] + a[2][2]; }
};

}  // namespace bagnold::dem
