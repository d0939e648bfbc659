#include "bagnold/homogenization/coarse_graining.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <omp.h>
#include <utility>
#include <stdexcept>

namespace bagnold::homogenization {

std::size_t CoarseGrainingGrid::nodes() const {
  std::size_t n = 1;
  for (const GridAxis& a : axes) n *= a.points;
  return n;
}

double CoarseGrainingGrid::cell_volume() const {
  double v = extent;
  for (const GridAxis& a : axes) v *= a.spacing();
  return v;
}

Eigen::Vector3d CoarseGrainingGrid::node_position(std::size_t node) const {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (const GridAxis& a : axes) {
    x(a.axis) = a.lower + (double(node % a.points) + 0.5) * a.spacing();
    node /= a.points;
  }
  return x;
}

namespace {

double component(const Vec3& v, int axis) { return axis == 0 ? v.x : (axis == 1 ? v.y : v.z); }

void check(const CoarseGrainingGrid& grid) {
  const auto& a = grid.axes;
  if (a.empty() || a.size() > 3) throw std::invalid_argument("coarse_grain: one, two or three grid axes");
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k].axis < 0 || a[k].axis > 2 || (k > 0 && a[k - 1].axis >= a[k].axis))
      throw std::invalid_argument("coarse_grain: grid axes must be distinct among x, y, z, in increasing order");
    if (a[k].points == 0 || !(a[k].upper > a[k].lower))
      throw std::invalid_argument("coarse_grain: a grid axis needs a cell and a positive length");
  }
}

// Where a point or a leg deposits: node, weight (the cell average of the kernel, or its line
// integral), and the Lees-Edwards image it came through (0: none, +-1: one period up or down, ...).
struct NodeWeight {
  std::size_t node;
  double weight;
  int image;
};

// Gauss-Legendre nodes and weights on [-1, 1]: the roots of P_n by Newton's method from
// Tricomi's estimate cos(pi (k - 1/4) / (n + 1/2)), the weights 2 / ((1 - x^2) P_n'(x)^2).
struct GaussLegendreRule {
  std::vector<double> node, weight;
  explicit GaussLegendreRule(int n) {
    for (int k = 1; k <= n; ++k) {
      double x = std::cos(std::numbers::pi * (k - 0.25) / (n + 0.5)), derivative = 0.0;
      for (int iteration = 0; iteration < 100; ++iteration) {
        double p = 1.0, previous = 0.0;  // P_m(x) by the three-term recurrence
        for (int m = 1; m <= n; ++m) {
          const double next = ((2.0 * m - 1.0) * x * p - (m - 1.0) * previous) / m;
          previous = p;
          p = next;
        }
        derivative = n * (x * p - previous) / (x * x - 1.0);
        const double step = p / derivative;
        x -= step;
        if (std::abs(step) < 1e-16) break;
      }
      node.push_back(x);
      weight.push_back(2.0 / ((1.0 - x * x) * derivative * derivative));
    }
  }
};

class Deposition {
 public:
  explicit Deposition(const CoarseGraining& cg) : cg_(cg), kernel_(cg.kernel) {
    for (std::size_t a = 0; a < cg.grid.axes.size(); ++a)
      if (cg.grid.axes[a].axis == 1 && cg.grid.axes[a].periodic) sheared_ = int(a);
  }

  // The weights of a point (l = 0) or, on a 1D grid, of the leg from x along l.
  const std::vector<NodeWeight>& of(const Vec3& x, const Vec3& l) {
    out_.clear();
    deposit(x, l, 1.0);
    return out_;
  }

  // The weights of the leg from x along l on any grid: exact on a 1D grid; on 2D and 3D grids
  // Gauss-Legendre sums over the pieces of the leg on which the integrand, the product of the
  // cell averages of the kernel along each grid axis, is smooth. The cell average
  // (F(b - x) - F(a - x)) / h of a cell [a, b] is smooth in x except where an end of the kernel's
  // support crosses a cell edge, x = e -+ c (the cut Gaussian jumps there, so the average has a
  // kink), and for Lucy's kernel also at x = e (its |x|^3 term): the leg is split at every such
  // crossing (through every Lees-Edwards image, whose x is shifted). Between them Lucy's averages
  // are polynomials of degree 5 per axis, whose product of degree 5 x axes the rule of
  // (5 axes + 1) / 2 points integrates exactly; the Gaussian's are analytic on the scale w, and
  // pieces no longer than w/2 (w/4) with 5 (4) points leave an error near 1e-13 of the integral
  // (the Gauss-Legendre remainder with the Gaussian's 2n-th derivative, ~(2n-1)!! / w^2n).
  const std::vector<NodeWeight>& of_leg(const Vec3& x, const Vec3& l) {
    const std::vector<GridAxis>& axes = cg_.grid.axes;
    if (axes.size() == 1) return of(x, l);
    out_.clear();
    breaks_.assign({0.0, 1.0});
    const auto [lowest, highest] = images(x, l);
    double longest = 0.0;
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const int axis = axes[a].axis;
      longest = std::max(longest, std::abs(component(l, axis)));
      const bool shifted = axis == 0 && sheared_ >= 0;
      for (int m = shifted ? lowest : 0; m <= (shifted ? highest : 0); ++m)
        add_breaks(axes[a], component(x, axis) + m * cg_.sheared_images.offset * double(shifted), component(l, axis));
    }
    std::sort(breaks_.begin(), breaks_.end());
    const bool gaussian = kernel_.shape() == KernelShape::gaussian;
    static const GaussLegendreRule four(4), five(5), six(6), eight(8);
    const GaussLegendreRule& lucy_rule = axes.size() == 2 ? six : eight;
    const double w = kernel_.width();
    for (std::size_t b = 0; b + 1 < breaks_.size(); ++b) {
      const double s0 = breaks_[b], s1 = breaks_[b + 1];
      if (!(s1 > s0)) continue;
      const int pieces = gaussian ? std::max(1, int(std::ceil((s1 - s0) * longest / (0.5 * w)))) : 1;
      const double piece = (s1 - s0) / double(pieces);
      const GaussLegendreRule& rule = !gaussian ? lucy_rule : (piece * longest <= 0.25 * w ? four : five);
      for (int p = 0; p < pieces; ++p)
        for (std::size_t q = 0; q < rule.node.size(); ++q) {
          const double s = s0 + piece * (double(p) + 0.5 * (1.0 + rule.node[q]));
          deposit(x + s * l, Vec3{}, 0.5 * piece * rule.weight[q]);
        }
    }
    return out_;
  }

 private:
  struct AxisWeight {
    std::size_t index;
    double weight;
  };

  // The leg parameters s in (0, 1) where the coordinate x + s l along `axis` meets a cell edge
  // shifted by -c, +c (and 0 for Lucy's kernel): the kinks of the cell averages.
  void add_breaks(const GridAxis& axis, double x, double l) {
    if (l == 0.0) return;
    const double h = axis.spacing(), c = kernel_.cutoff();
    const double lo = std::min(x, x + l), hi = std::max(x, x + l);
    for (const double shift : {-c, 0.0, c}) {
      if (shift == 0.0 && kernel_.shape() == KernelShape::gaussian) continue;
      double first = std::ceil((lo - shift - axis.lower) / h), last = std::floor((hi - shift - axis.lower) / h);
      if (!axis.periodic) first = std::max(first, 0.0), last = std::min(last, double(axis.points));
      for (double k = first; k <= last; ++k) {
        const double s = (axis.lower + k * h + shift - x) / l;
        if (s > 0.0 && s < 1.0) breaks_.push_back(s);
      }
    }
  }

  // The Lees-Edwards images (periods up along y) that a point or leg from x along l reaches.
  std::pair<int, int> images(const Vec3& x, const Vec3& l) const {
    if (sheared_ < 0) return {0, 0};
    const GridAxis& y = cg_.grid.axes[std::size_t(sheared_)];
    const double period = y.upper - y.lower, c = kernel_.cutoff();
    return {int(std::floor((y.lower - std::max(x.y, x.y + l.y) - c) / period)),
            int(std::ceil((y.upper - std::min(x.y, x.y + l.y) + c) / period))};
  }

  // Cells of grid axis `a` reached from x along l in one image (no wrapping).
  void cells(std::size_t a, double x, double l, std::vector<AxisWeight>& list) {
    const GridAxis& axis = cg_.grid.axes[a];
    const double h = axis.spacing(), c = kernel_.cutoff();
    const double lo = std::min(x, x + l) - c, hi = std::max(x, x + l) + c;
    const double first = std::max(0.0, std::floor((lo - axis.lower) / h));
    const double last = std::min(double(axis.points) - 1.0, std::floor((hi - axis.lower) / h));
    if (last < first) return;
    const std::size_t k0 = std::size_t(first), k1 = std::size_t(last);
    // A leg shorter than 1e-6 w along this axis: the kernel at its middle (the G difference would
    // lose digits; the midpoint rule errs by (l/w)^2 / 24).
    const bool point = std::abs(l) < 1e-6 * kernel_.width();
    const double mid = x + 0.5 * l;
    const auto edge_value = [&](std::size_t k) {
      const double e = axis.lower + double(k) * h;
      return point ? kernel_.cumulative(e - mid) : kernel_.second_cumulative(e - x) - kernel_.second_cumulative(e - x - l);
    };
    const double scale = point ? 1.0 / h : 1.0 / (l * h);
    double below = edge_value(k0);
    for (std::size_t k = k0; k <= k1; ++k) {
      const double above = edge_value(k + 1);
      if (above != below) list.push_back({k, scale * (above - below)});
      below = above;
    }
  }

  // The same through every periodic image of the axis.
  void cells_with_images(std::size_t a, double x, double l, std::vector<AxisWeight>& list) {
    const GridAxis& axis = cg_.grid.axes[a];
    if (!axis.periodic) return cells(a, x, l, list);
    const double period = axis.upper - axis.lower, c = kernel_.cutoff();
    const double lo = std::min(x, x + l) - c, hi = std::max(x, x + l) + c;
    for (double m = std::floor((axis.lower - hi) / period); m <= std::ceil((axis.upper - lo) / period); ++m)
      cells(a, x + m * period, l, list);
  }

  void deposit(const Vec3& x, const Vec3& l, double scale) {
    const std::vector<GridAxis>& axes = cg_.grid.axes;
    const auto [lowest, highest] = images(x, l);
    const double period = sheared_ >= 0 ? axes[std::size_t(sheared_)].upper - axes[std::size_t(sheared_)].lower : 0.0;
    for (int m = lowest; m <= highest; ++m) {
      const Vec3 image{x.x + m * cg_.sheared_images.offset, x.y + m * period, x.z};
      bool reached = true;
      for (std::size_t a = 0; a < 3; ++a) {
        lists_[a].clear();
        if (a >= axes.size()) {
          lists_[a].push_back({0, 1.0});
          continue;
        }
        const int axis = axes[a].axis;
        if (int(a) == sheared_)
          cells(a, image.y, l.y, lists_[a]);
        else
          cells_with_images(a, component(image, axis), component(l, axis), lists_[a]);
        reached = reached && !lists_[a].empty();
      }
      if (!reached) continue;
      const std::size_t n0 = axes[0].points, n1 = axes.size() > 1 ? axes[1].points : 1;
      for (const AxisWeight& k2 : lists_[2])
        for (const AxisWeight& k1 : lists_[1])
          for (const AxisWeight& k0 : lists_[0])
            out_.push_back({k0.index + n0 * (k1.index + n1 * k2.index), scale * k0.weight * k1.weight * k2.weight, m});
    }
  }

  const CoarseGraining& cg_;
  const CoarseGrainingKernel& kernel_;
  int sheared_ = -1;  // the grid axis of a periodic y, where the Lees-Edwards images enter
  std::vector<double> breaks_;  // of the leg being integrated
  std::array<std::vector<AxisWeight>, 3> lists_;
  std::vector<NodeWeight> out_;
};

}  // namespace

namespace {

CoarseGrainedSample empty_sample(std::size_t nodes, bool about_mean_flow) {
  CoarseGrainedSample s;
  s.density.assign(nodes, 0.0);
  s.momentum_density.assign(nodes, Eigen::Vector3d::Zero());
  s.momentum_flux.assign(nodes, Eigen::Matrix3d::Zero());
  s.contact_stress.assign(nodes, Eigen::Matrix3d::Zero());
  s.about_mean_flow = about_mean_flow;
  return s;
}

// Deposits the particles [p0, p1) and the contacts [c0, c1) into s.
void deposit_block(std::span<const ParticleSample> particles, std::span<const ContactSample> contacts,
                   const CoarseGraining& cg, std::size_t p0, std::size_t p1, std::size_t c0, std::size_t c1,
                   CoarseGrainedSample& s) {
  const double per_volume = 1.0 / cg.grid.extent;  // the kernel's spread over the directions averaged out
  Deposition deposition(cg);
  const Eigen::Vector3d jump(cg.sheared_images.velocity, 0.0, 0.0);
  for (const ParticleSample& p : particles.subspan(p0, p1 - p0)) {
    const Eigen::Vector3d v = to_eigen(p.velocity);
    const Eigen::Vector3d fluctuation = cg.mean_flow ? Eigen::Vector3d(to_eigen(p.velocity - cg.mean_flow->velocity(p.position))) : v;
    const Eigen::Matrix3d flux = p.mass * fluctuation * fluctuation.transpose();
    for (const NodeWeight& w : deposition.of(p.position, Vec3{})) {
      const double mass = p.mass * w.weight * per_volume;
      const Eigen::Vector3d image_velocity = v + double(w.image) * jump;
      s.density[w.node] += mass;
      s.momentum_density[w.node] += mass * image_velocity;
      s.momentum_flux[w.node] += cg.mean_flow ? Eigen::Matrix3d(w.weight * per_volume * flux)
                                              : Eigen::Matrix3d(mass * image_velocity * image_velocity.transpose());
    }
  }
  for (const ContactSample& c : contacts.subspan(c0, c1 - c0)) {
    if (c.kind != InteractionKind::contact) continue;
    const Eigen::Vector3d f = to_eigen(c.force);
    const Vec3& start = particles[c.j].position;
    const auto deposit = [&](const Vec3& from, const Vec3& leg) {
      const Eigen::Matrix3d virial = per_volume * f * to_eigen(leg).transpose();
      for (const NodeWeight& w : deposition.of_leg(from, leg)) s.contact_stress[w.node] += w.weight * virial;
    };
    // j's centre to the contact point, then the contact point to i's centre; one leg when the
    // contact point lies on the line of centres (spheres), where the two add up to it exactly.
    const Vec3 centres = c.branch_j - c.branch_i;
    const double along = dem::dot(c.branch_j, centres), length2 = dem::norm2(centres);
    const bool on_the_line = dem::norm2(dem::cross(c.branch_j, centres)) <= 1e-24 * dem::norm2(c.branch_j) * length2 &&
                             along >= 0.0 && along <= length2;
    if (on_the_line) {
      deposit(start, centres);
    } else {
      deposit(start, c.branch_j);
      deposit(start + c.branch_j, -1.0 * c.branch_i);
    }
  }
}

}  // namespace

// Block b of `threads` deposits the b-th contiguous share of the particles and of the contacts
// into its own node buffer; the buffers are then summed node by node in block order. The result
// depends on the number of blocks only, not on which OpenMP thread ran which block.
CoarseGrainedSample coarse_grain_sample(std::span<const ParticleSample> particles,
                                        std::span<const ContactSample> contacts, const CoarseGraining& cg) {
  check(cg.grid);
  const std::size_t nodes = cg.grid.nodes(), blocks = std::size_t(std::max(1, cg.threads));
  std::vector<CoarseGrainedSample> part(blocks);
  const auto share = [blocks](std::size_t n, std::size_t b) { return n * b / blocks; };
#pragma omp parallel num_threads(int(blocks))
  {
    const std::size_t stride = std::size_t(omp_get_num_threads());
    for (std::size_t b = std::size_t(omp_get_thread_num()); b < blocks; b += stride) {
      part[b] = empty_sample(nodes, cg.mean_flow.has_value());
      deposit_block(particles, contacts, cg, share(particles.size(), b), share(particles.size(), b + 1),
                    share(contacts.size(), b), share(contacts.size(), b + 1), part[b]);
    }
  }
  CoarseGrainedSample& s = part[0];
#pragma omp parallel for num_threads(int(blocks)) schedule(static)
  for (std::size_t k = 0; k < nodes; ++k)
    for (std::size_t b = 1; b < blocks; ++b) {
      s.density[k] += part[b].density[k];
      s.momentum_density[k] += part[b].momentum_density[k];
      s.momentum_flux[k] += part[b].momentum_flux[k];
      s.contact_stress[k] += part[b].contact_stress[k];
    }
  return std::move(s);
}

CoarseGrainedFields fields_of(const CoarseGrainedSample& s, const CoarseGrainingGrid& grid) {
  const std::size_t nodes = s.density.size();
  CoarseGrainedFields f;
  for (std::size_t k = 0; k < nodes; ++k) f.position.push_back(grid.node_position(k));
  f.density = s.density;
  f.momentum_density = s.momentum_density;
  f.velocity.assign(nodes, Eigen::Vector3d::Zero());
  f.kinetic_stress = s.momentum_flux;
  f.contact_stress = s.contact_stress;
  for (std::size_t k = 0; k < nodes; ++k)
    if (s.density[k] > 0.0) {
      f.velocity[k] = s.momentum_density[k] / s.density[k];
      if (!s.about_mean_flow) f.kinetic_stress[k] -= s.density[k] * f.velocity[k] * f.velocity[k].transpose();
    }
  return f;
}

}  // namespace bagnold::homogenization
