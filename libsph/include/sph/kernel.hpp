#pragma once
/// Smoothing kernels W(r, h) with support radius 2h, in D = 2 or 3 dimensions.
///
/// - cubic spline (Monaghan & Lattanzio 1985), the kernel of the paper;
/// - Wendland C2 (Wendland 1995), DualSPHysics's default, which does not pair particles up.
/// Both are evaluated analytically; the gradient is returned as the factor F(r) = (dW/dr)/r so that
/// grad_i W_ij = F(r_ij) x_ij with x_ij = x_i - x_j, which needs no square root or division.
#include <sph/real.hpp>

#include <algorithm>
#include <numbers>
#include <string_view>

namespace sph {

enum class KernelType { cubic_spline, wendland_c2 };

template <int D>
class Kernel {
  static_assert(D == 2 || D == 3, "kernels are defined for 2D and 3D");

 public:
  Kernel(KernelType type, Real h) : type_(type), h_(h), inv_h_(Real(1) / h) {
    constexpr double pi = std::numbers::pi;
    const double hd = D == 2 ? double(h) * h : double(h) * h * h;
    if (type == KernelType::cubic_spline)
      sigma_ = Real((D == 2 ? 10.0 / (7.0 * pi) : 1.0 / pi) / hd);
    else
      sigma_ = Real((D == 2 ? 7.0 / (4.0 * pi) : 21.0 / (16.0 * pi)) / hd);
  }

  KernelType type() const { return type_; }
  Real h() const { return h_; }
  Real support_radius() const { return 2 * h_; }

  /// W(r) for r >= 0 (zero beyond 2h).
  Real W(Real r) const {
    return type_ == KernelType::wendland_c2 ? W_of<KernelType::wendland_c2>(r) : W_of<KernelType::cubic_spline>(r);
  }

  /// dW/dr divided by r (so grad_i W_ij = F x_ij); finite at r = 0 for both kernels.
  Real F(Real r) const {
    return type_ == KernelType::wendland_c2 ? F_of<KernelType::wendland_c2>(r) : F_of<KernelType::cubic_spline>(r);
  }

  /// W for a kernel type known at compile time (hot loops dispatch once, outside the loop).
  template <KernelType T>
  Real W_of(Real r) const {
    const Real q = r * inv_h_;
    if (q >= 2) return 0;
    if constexpr (T == KernelType::wendland_c2) {
      const Real s = 1 - Real(0.5) * q;
      const Real s2 = s * s;
      return sigma_ * s2 * s2 * (2 * q + 1);
    } else {
      if (q < 1) return sigma_ * (1 - Real(1.5) * q * q + Real(0.75) * q * q * q);
      const Real s = 2 - q;
      return sigma_ * Real(0.25) * s * s * s;
    }
  }

  /// F for a kernel type known at compile time.
  template <KernelType T>
  Real F_of(Real r) const {
    const Real q = r * inv_h_;
    if (q >= 2) return 0;
    const Real c = sigma_ * inv_h_ * inv_h_;
    if constexpr (T == KernelType::wendland_c2) {
      const Real s = 1 - Real(0.5) * q;
      return Real(-5) * c * s * s * s;  // dW/dq = -5 q s^3 sigma
    } else {
      if (q < 1) return c * (Real(-3) + Real(2.25) * q);
      const Real s = 2 - q;
      return q > 0 ? Real(-0.75) * c * s * s / q : 0;
    }
  }

  /// F for r inside the support, without branches, so a loop over a pair list vectorises: the
  /// same value as F_of for r < 2h (and -0 instead of 0 at or beyond 2h, which adds nothing).
  template <KernelType T>
  Real F_inside(Real r) const {
    const Real q = r * inv_h_;
    const Real c = sigma_ * inv_h_ * inv_h_;
    if constexpr (T == KernelType::wendland_c2) {
      const Real s = std::max(1 - Real(0.5) * q, Real(0));
      return Real(-5) * c * s * s * s;
    } else {
      const Real s = std::max(2 - q, Real(0));
      const Real inner = c * (Real(-3) + Real(2.25) * q);
      const Real outer = Real(-0.75) * c * s * s / q;  // q >= 1 where it is taken
      return q < 1 ? inner : outer;
    }
  }

  /// dW/dr.
  Real dW(Real r) const { return F(r) * r; }

 private:
  KernelType type_;
  Real h_, inv_h_;
  Real sigma_;
};

std::string_view kernel_name(KernelType t);
/// Parses "cubic_spline" or "wendland_c2"; throws std::invalid_argument otherwise.
KernelType parse_kernel(std::string_view name);

}  // namespace sph
