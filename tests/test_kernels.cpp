// The SPH kernels: unit integral, gradient consistent with the value, antisymmetry, compact
// support, monotonicity, and the discrete lattice sum that sets the rest state of a fluid block.
#include "hydrolink/sph/kernel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <type_traits>

namespace hydrolink::sph {
namespace {

// 0.02 m is the support of the documented 5 mm particles; 1 m checks nothing depends on units.
constexpr float kSupports[] = {0.02f, 0.04f, 1.0f};

template <class Kernel>
std::string name_of();
template <>
std::string name_of<CubicKernel>() {
  return "cubic";
}
template <>
std::string name_of<WendlandKernel>() {
  return "wendland";
}

// What was measured, printed so that a reader of the log sees the numbers behind a pass.
void report(const std::string &what, double value) {
  std::printf("[ measured ] %-48s %.9g\n", what.c_str(), value);
  ::testing::Test::RecordProperty(what, std::to_string(value));
}

template <class Kernel>
class KernelTest : public ::testing::Test {};
using Kernels = ::testing::Types<CubicKernel, WendlandKernel>;
TYPED_TEST_SUITE(KernelTest, Kernels);

TYPED_TEST(KernelTest, RadialIntegralIsOne) {
  for (float h : kSupports) {
    const TypeParam kernel(h);
    // Midpoint rule on 4 pi r^2 W(r) over [0, h]; both kernels are C2, so 1e5 samples leave a
    // quadrature error far below the 1e-3 tolerance.
    constexpr int kSamples = 100000;
    const double dr = static_cast<double>(h) / kSamples;
    double integral = 0.0;
    for (int i = 0; i < kSamples; ++i) {
      const double r = (i + 0.5) * dr;
      integral += 4.0 * std::numbers::pi * r * r * kernel.value(static_cast<float>(r)) * dr;
    }
    report(name_of<TypeParam>() + " radial integral, h=" + std::to_string(h), integral);
    EXPECT_NEAR(integral, 1.0, 1e-3) << "h = " << h;
  }
}

TYPED_TEST(KernelTest, LatticeIntegralIsOne) {
  for (float h : kSupports) {
    const TypeParam kernel(h);
    // Riemann sum over a 3D lattice of spacing h/20: an independent check of the 3D
    // normalisation constant (not only of the radial profile).
    constexpr int kSteps = 20;
    const double s = static_cast<double>(h) / kSteps;
    double sum = 0.0;
    for (int i = -kSteps; i <= kSteps; ++i)
      for (int j = -kSteps; j <= kSteps; ++j)
        for (int k = -kSteps; k <= kSteps; ++k) {
          const double r = s * std::sqrt(static_cast<double>(i * i + j * j + k * k));
          sum += kernel.value(static_cast<float>(r));
        }
    const double integral = sum * s * s * s;
    report(name_of<TypeParam>() + " lattice integral h/20, h=" + std::to_string(h), integral);
    EXPECT_NEAR(integral, 1.0, 1e-3) << "h = " << h;
  }
}

TYPED_TEST(KernelTest, GradientMatchesFiniteDifference) {
  std::mt19937 rng(12345);
  for (float h : kSupports) {
    const TypeParam kernel(h);
    // Largest |grad W|, on a fine radial scan: the scale of the absolute tolerance, where the
    // gradient itself vanishes (at r -> 0 for the cubic spline, r -> h for both).
    float g_max = 0.0f;
    for (int i = 1; i < 10000; ++i) {
      const float r = h * i / 10000.0f;
      g_max = std::max(g_max, std::abs(kernel.gradient_factor(r) * r));
    }
    std::uniform_real_distribution<float> radius(0.01f * h, 0.99f * h);
    std::normal_distribution<float> normal;
    // Fourth-order central differences of the float value(), at step 5e-3 h: the truncation
    // error is ~1e-9 (~1e-4 across the jump of the cubic's third derivative at q = 1/2) and the
    // rounding error of value() itself, ~1e-7 of W(0) / step, stays below 1e-4 of g_max.
    const double e = 5e-3 * h;
    auto w = [&](const Vec3 &p) {
      return static_cast<double>(kernel.value(static_cast<float>(p.norm())));
    };
    double worst = 0.0;
    int failures = 0;
    for (int n = 0; n < 2000; ++n) {
      Vec3f dir(normal(rng), normal(rng), normal(rng));
      const Vec3f r = radius(rng) * dir.normalized();
      const Vec3f gf = kernel.gradient(r);
      const Vec3 g = gf.cast<double>();
      const Vec3 rd = r.cast<double>();
      Vec3 fd;
      for (int a = 0; a < 3; ++a) {
        const Vec3 s = e * Vec3::Unit(a);
        fd[a] = (8.0 * (w(rd + s) - w(rd - s)) - (w(rd + 2.0 * s) - w(rd - 2.0 * s))) / (12.0 * e);
      }
      const double err = (g - fd).norm() / (g.norm() + 1e-2 * g_max);
      worst = std::max(worst, err);
      if (err > 1e-3 && failures++ < 5)
        ADD_FAILURE() << "h = " << h << ", r = " << r.transpose() << ": grad " << g.transpose()
                      << " vs finite difference " << fd.transpose();
    }
    report(name_of<TypeParam>() + " max rel. gradient error vs FD, h=" + std::to_string(h), worst);
  }
}

TYPED_TEST(KernelTest, GradientIsAntisymmetric) {
  std::mt19937 rng(777);
  for (float h : kSupports) {
    const TypeParam kernel(h);
    std::uniform_real_distribution<float> coord(-1.2f * h, 1.2f * h);
    for (int n = 0; n < 5000; ++n) {
      const Vec3f r(coord(rng), coord(rng), coord(rng));
      const Vec3f a = kernel.gradient(r), b = kernel.gradient(-r);
      // Exact: pairwise forces cancel bit for bit, so momentum is conserved to rounding.
      for (int k = 0; k < 3; ++k) ASSERT_EQ(a[k], -b[k]) << "r = " << r.transpose();
    }
  }
}

TYPED_TEST(KernelTest, CompactSupport) {
  std::mt19937 rng(99);
  for (float h : kSupports) {
    const TypeParam kernel(h);
    const float above = std::nextafter(h, std::numeric_limits<float>::infinity());
    for (float r : {h, above, 1.5f * h, 10.0f * h, 1e6f * h}) {
      EXPECT_EQ(kernel.value(r), 0.0f) << "h = " << h << ", r = " << r;
      EXPECT_EQ(kernel.gradient_factor(r), 0.0f) << "h = " << h << ", r = " << r;
    }
    for (const Vec3f &r : {Vec3f(h, 0, 0), Vec3f(0, -h, 0), Vec3f(0, 0, above)})
      EXPECT_EQ(kernel.gradient(r), Vec3f(Vec3f::Zero())) << "h = " << h;
    // Random vectors at or beyond the support (norm() >= h as computed in float).
    std::normal_distribution<float> normal;
    std::uniform_real_distribution<float> scale(1.0f, 3.0f);
    for (int n = 0; n < 1000; ++n) {
      Vec3f r = Vec3f(normal(rng), normal(rng), normal(rng)).normalized() * (h * scale(rng));
      while (r.norm() < h) r *= 1.0f + 1e-6f;
      EXPECT_EQ(kernel.gradient(r), Vec3f(Vec3f::Zero())) << "r = " << r.transpose();
    }
    // Just inside: still positive (the support is not shorter than advertised), never negative.
    EXPECT_GT(kernel.value(0.999f * h), 0.0f) << "h = " << h;
    EXPECT_LT(kernel.gradient_factor(0.999f * h), 0.0f) << "h = " << h;
    EXPECT_GE(kernel.value(std::nextafter(h, 0.0f)), 0.0f) << "h = " << h;
    report(name_of<TypeParam>() + " W(0.999 h) / W(0), h=" + std::to_string(h),
           kernel.value(0.999f * h) / kernel.value(0.0f));
  }
}

TYPED_TEST(KernelTest, PositiveAtZeroAndDecreasing) {
  for (float h : kSupports) {
    const TypeParam kernel(h);
    const double h3 = static_cast<double>(h) * h * h;
    // Peak values of the published normalisations: 8/(pi h^3) and 21/(2 pi h^3).
    const double expected_w0 = std::is_same_v<TypeParam, CubicKernel>
                                   ? 8.0 / (std::numbers::pi * h3)
                                   : 21.0 / (2.0 * std::numbers::pi * h3);
    EXPECT_GT(kernel.value(0.0f), 0.0f);
    EXPECT_NEAR(kernel.value(0.0f) / expected_w0, 1.0, 1e-6) << "h = " << h;
    const Vec3f zero = Vec3f::Zero();
    EXPECT_EQ(kernel.gradient(zero), zero);
    // Non-increasing on a fine scan up to float rounding: near r = 0 the slope vanishes and the
    // float formula may step up by an ulp (Wendland's (1-q)^4 (1+4q) does); strictly
    // decreasing on a coarse scan; the gradient never points outwards.
    const float w0 = kernel.value(0.0f);
    float previous = w0;
    double max_rise = 0.0;
    for (int i = 1; i <= 20000; ++i) {
      const float r = h * i / 20000.0f;
      const float w = kernel.value(r);
      max_rise = std::max(max_rise, static_cast<double>(w - previous) / w0);
      ASSERT_LE(w - previous, 1e-6f * w0) << "h = " << h << ", r = " << r;
      ASSERT_LE(kernel.gradient_factor(r), 0.0f) << "h = " << h << ", r = " << r;
      previous = w;
    }
    report(name_of<TypeParam>() + " max rise of W on a scan / W(0), h=" + std::to_string(h),
           max_rise);
    for (int i = 1; i < 100; ++i)
      EXPECT_LT(kernel.value(h * i / 100.0f), kernel.value(h * (i - 1) / 100.0f))
          << "h = " << h << ", q = " << i / 100.0;
  }
}

// Particles start on a cubic lattice of spacing d = 2 r = h / 2 (driver/build.cpp), so the SPH
// density of an interior particle at rest is its mass times the lattice sum of W. The masses
// are rho0 / lattice_sum(), so that a resting block starts at its rest density whatever the kernel
// (otherwise the solver sees a compressed block and it jumps at t = 0).
TYPED_TEST(KernelTest, LatticeDensitySumAtHalfSupportSpacing) {
  for (float h : kSupports) {
    const TypeParam kernel(h);
    const double d = 0.5 * h;
    double sum = 0.0;
    for (int i = -2; i <= 2; ++i)  // |n| d < h needs |n| < 2
      for (int j = -2; j <= 2; ++j)
        for (int k = -2; k <= 2; ++k) {
          const double r = d * std::sqrt(static_cast<double>(i * i + j * j + k * k));
          sum += d * d * d * kernel.value(static_cast<float>(r));
        }
    report(name_of<TypeParam>() + " lattice density sum d=h/2, h=" + std::to_string(h), sum);
    // The library's sum, which sets the particle masses, must agree with this one.
    EXPECT_NEAR(lattice_sum(kernel, d) * d * d * d, sum, 1e-6 * sum);
    // Cubic is within 0.01 % of 1 by construction of its normalisation; Wendland C2 at this
    // support is 3.4 % above, which the particle masses absorb (test_build checks it).
    if constexpr (std::is_same_v<TypeParam, CubicKernel>) {
      EXPECT_NEAR(sum, 1.0, 1e-3);
    }
  }
}

}  // namespace
}  // namespace hydrolink::sph
