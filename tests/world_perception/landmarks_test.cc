#include "service/world/perception/landmarks.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace ss2d {
namespace {

TEST(LandmarksTest, FiftyFiveUniqueNames) {
  std::set<std::string> names;
  for (const Landmark& l : AllLandmarks()) names.insert(std::string(l.name));
  EXPECT_EQ(names.size(), 55u);
}

TEST(LandmarksTest, KnownCoordinates) {
  EXPECT_EQ(*LandmarkPosition("f c"), Vector2D(0, 0));
  EXPECT_EQ(*LandmarkPosition("f p r t"), Vector2D(36, -20.16));
  EXPECT_EQ(*LandmarkPosition("g l"), Vector2D(-52.5, 0));
  EXPECT_EQ(*LandmarkPosition("f t l 40"), Vector2D(-40, -39));
  EXPECT_EQ(*LandmarkPosition("f r b 30"), Vector2D(57.5, 30));
  EXPECT_EQ(*LandmarkPosition("f g l b"), Vector2D(-52.5, 7.01));
  EXPECT_FALSE(LandmarkPosition("F").has_value());
  EXPECT_FALSE(LandmarkPosition("f x").has_value());
  ASSERT_TRUE(LineByName("t").has_value());
  EXPECT_EQ(LineByName("t")->value, -34.0);
  EXPECT_FALSE(LineByName("q").has_value());
}

}  // namespace
}  // namespace ss2d
