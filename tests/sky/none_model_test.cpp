// `none`: the object passes unchanged and the sky is black, for any view and length.
#include "core/sky/none_model.h"

#include <gtest/gtest.h>

namespace skyrender {
namespace {

TEST(NoneModel, ObjectPassesUnchangedAndSkyIsBlack) {
  auto model = make_none_model();
  EXPECT_EQ(model->name(), "none");
  EXPECT_TRUE(model->prepare(SkyConditions{}));
  for (const glm::dvec3 v : {glm::dvec3{0, 0, 1}, glm::dvec3{1, 0, 0}, glm::dvec3{0, 0, -1}}) {
    EXPECT_EQ(model->sky_radiance(v), Rgb{0.0f});
    for (double d_m : {0.0, 1e-3, 1e3, 600e3}) {
      const SegmentLight s = model->segment(v, d_m);
      EXPECT_EQ(s.transmittance, Rgb{1.0f});
      EXPECT_EQ(s.inscatter, Rgb{0.0f});
    }
  }
}

TEST(NoneModel, PrepareRebuildsOnlyWhenConditionsChange) {
  auto model = make_none_model();
  SkyConditions c;
  EXPECT_TRUE(model->prepare(c));
  EXPECT_FALSE(model->prepare(c));
  c.sun_zenith_rad = 0.5;
  EXPECT_TRUE(model->prepare(c));
  EXPECT_EQ(model->rebuild_count(), 2u);
}

}  // namespace
}  // namespace skyrender
