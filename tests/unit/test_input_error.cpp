#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mpcg/common/input_error.hpp"

namespace mpcg {
namespace {

TEST(InputError, NamesTheField) {
  try {
    require_positive("Tp", -1.0);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "Tp");
    EXPECT_NE(std::string(error.what()).find("Tp"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("> 0"), std::string::npos);
  }
}

TEST(InputError, RejectsNonFiniteValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(require_finite("d0", nan), InputError);
  EXPECT_THROW(require_finite("d0", inf), InputError);
  EXPECT_THROW(require_non_negative("Kd", nan), InputError);
  EXPECT_THROW(require_positive("U", inf), InputError);
}

TEST(InputError, AcceptsValidValues) {
  EXPECT_NO_THROW(require_finite("d0", -5.0));
  EXPECT_NO_THROW(require_non_negative("Kd", 0.0));
  EXPECT_NO_THROW(require_positive("U", 0.5));
  EXPECT_THROW(require_non_negative("Kd", -1e-12), InputError);
  EXPECT_THROW(require_positive("U", 0.0), InputError);
}

}  // namespace
}  // namespace mpcg
