// The firmware localizer's float trigonometry (firmware/app/fw_mathf.c) against libm's double
// functions over the domains fw_ml.c uses it on: atan2 on every direction and a range of
// magnitudes (the off-axis angle atan2(rho, a_z), the seed's heading atan2(cross, dot)), sine and
// cosine on headings and off-axis angles (|a| <= 8, past the few turns the code can see). The
// bounds are the measured maxima (printed) with a small margin; fw_mathf.h states them and fw_ml.h
// derives the pose's share from them.
#include "firmware/app/fw_mathf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace omninav {
namespace {

constexpr double kPi = 3.14159265358979323846;

// |fw_atan2f(y, x) - atan2(y, x)| with the difference taken across the +-pi cut.
double atan2_error(float y, float x) {
  double d = static_cast<double>(fw_atan2f(y, x)) - std::atan2(static_cast<double>(y), static_cast<double>(x));
  if (d > kPi) d -= 2.0 * kPi;
  if (d < -kPi) d += 2.0 * kPi;
  return std::fabs(d);
}

// Within 1.9e-7 rad where x > 0 (|atan2| < pi/2: the off-axis angle), within 3.2e-7 everywhere:
// past pi/2 the result's own float spacing is 2.4e-7 and pi - a adds float pi's 8.7e-8.
TEST(FirmwareMathf, Atan2IsWithinItsStatedBoundInEveryDirection) {
  double worst = 0.0, worst_right = 0.0;
  for (int k = 0; k <= 200000; ++k) {
    const double angle = -kPi + 2.0 * kPi * k / 200000.0;
    for (const double magnitude : {1e-3, 0.37, 1.0, 2.65, 117.0, 3.0e4}) {
      const float y = static_cast<float>(magnitude * std::sin(angle)), x = static_cast<float>(magnitude * std::cos(angle));
      const double e = atan2_error(y, x);
      worst = std::max(worst, e);
      if (x > 0.0f) worst_right = std::max(worst_right, e);
    }
  }
  // the octant boundaries and axes exactly
  for (const float y : {0.0f, 1.0f, -1.0f, 2.5f})
    for (const float x : {1.0f, -1.0f, 2.5f, -2.5f, 1e-30f})
      if (!(y == 0.0f && x == 0.0f)) worst = std::max(worst, atan2_error(y, x));
  std::printf("fw_atan2f: max |error| %.3g rad (x > 0: %.3g) over 1.2 M directions and magnitudes\n", worst,
              worst_right);
  EXPECT_LE(worst_right, 1.9e-7);
  EXPECT_LE(worst, 3.2e-7);
  EXPECT_EQ(fw_atan2f(0.0f, 0.0f), 0.0f);
  EXPECT_TRUE(std::isnan(fw_atan2f(std::nanf(""), 1.0f)));
  EXPECT_TRUE(std::isnan(fw_atan2f(1.0f, std::nanf(""))));
}

TEST(FirmwareMathf, SineAndCosineAreWithinTheirStatedBound) {
  double worst = 0.0;
  for (int k = -800000; k <= 800000; ++k) {
    const float a = static_cast<float>(k * 1e-5);
    float s = 0.0f, c = 0.0f;
    fw_sincosf(a, &s, &c);
    worst = std::max(worst, std::fabs(static_cast<double>(s) - std::sin(static_cast<double>(a))));
    worst = std::max(worst, std::fabs(static_cast<double>(c) - std::cos(static_cast<double>(a))));
  }
  std::printf("fw_sincosf: max |error| %.3g over |a| <= 8 (1.6 M angles)\n", worst);
  EXPECT_LE(worst, 1.5e-7);
}

}  // namespace
}  // namespace omninav
