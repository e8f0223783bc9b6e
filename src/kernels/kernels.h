#pragma once
// Smoothing kernels with support 2h. Each provides W(r) and gradFactor(r) = (dW/dr)/r, so that
// grad_i W_ij = x_ij * gradFactor(r_ij): no division by r in the pair loop and no special
// case at r = 0.
#include <algorithm>
#include <numbers>
#include <string>
#include <vector>

namespace sph {

template <int Dim>
struct CubicSpline {
  static constexpr const char* name = "cubicSpline";
  static constexpr int dimension = Dim;
  double h, invH, support, support2, norm, gradNorm;

  explicit CubicSpline(double smoothingLength)
      : h(smoothingLength),
        invH(1.0 / h),
        support(2.0 * h),
        support2(support * support),
        // Monaghan & Lattanzio: 10/(7 pi h^2) in 2D, 1/(pi h^3) in 3D.
        norm(Dim == 2 ? 10.0 / (7.0 * std::numbers::pi * h * h)
                      : 1.0 / (std::numbers::pi * h * h * h)),
        gradNorm(norm / (h * h)) {}

  // Written without branches on q (the selects compile to blends): in the pair loop the
  // branches were unpredictable. Beyond the support both vanish.
  double W(double r) const {
    const double q = r * invH;  // a multiply: division is slow in the pair loop
    const double t = support2Edge(r, 2.0 - q), s = std::max(1.0 - q, 0.0);
    return norm * (0.25 * t * t * t - s * s * s);
  }

  double gradFactor(double r) const {
    const double q = r * invH;
    const double t = support2Edge(r, 2.0 - q);
    const double inner = gradNorm * (-3.0 + 2.25 * q);
    const double outer = -gradNorm * 0.75 * t * t / q;
    return q < 1.0 ? inner : outer;
  }

 private:
  // max(2 - q, 0), and exactly 0 from r = 2h on (r/h rounds; r * (1/h) may fall short of 2).
  double support2Edge(double r, double twoMinusQ) const {
    return r < support ? std::max(twoMinusQ, 0.0) : 0.0;
  }
};

template <int Dim>
struct WendlandC2 {
  static constexpr const char* name = "wendlandC2";
  static constexpr int dimension = Dim;
  double h, invH, support, support2, norm, gradNorm;

  explicit WendlandC2(double smoothingLength)
      : h(smoothingLength),
        invH(1.0 / h),
        support(2.0 * h),
        support2(support * support),
        // 7/(4 pi h^2) in 2D, 21/(16 pi h^3) in 3D (Wendland 1995, support 2h).
        norm(Dim == 2 ? 7.0 / (4.0 * std::numbers::pi * h * h)
                      : 21.0 / (16.0 * std::numbers::pi * h * h * h)),
        gradNorm(norm / (h * h)) {}

  double W(double r) const {
    const double q = r * invH;  // a multiply: division is slow in the pair loop
    const double t = r < support ? std::max(1.0 - 0.5 * q, 0.0) : 0.0;  // 0 from r = 2h on
    const double t2 = t * t;
    return norm * t2 * t2 * (2.0 * q + 1.0);
  }

  double gradFactor(double r) const {
    const double q = r * invH;
    const double t = r < support ? std::max(1.0 - 0.5 * q, 0.0) : 0.0;
    return -5.0 * gradNorm * t * t * t;
  }
};

enum class KernelType { cubicSpline, wendlandC2 };

inline const std::vector<std::string>& kernelNames() {
  static const std::vector<std::string> names{"cubicSpline", "wendlandC2"};
  return names;
}

}  // namespace sph
