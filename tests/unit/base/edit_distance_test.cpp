#include "recur/base/edit_distance.h"

#include <gtest/gtest.h>

namespace recur {

TEST(EditDistance, Basics) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(did_you_mean("gaol", {"goal", "start"}), " (did you mean \"goal\"?)");
  EXPECT_EQ(did_you_mean("xyz", {"goal", "start"}), "");
}

}  // namespace recur
