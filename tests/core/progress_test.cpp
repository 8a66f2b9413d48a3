#include "ov9d/core/progress.h"

#include <gtest/gtest.h>

namespace ov9d {
namespace {

TEST(Progress, FormatsDoneTotalRateAndEta) {
    EXPECT_EQ(Progress::format("render", 120, 1000, "frames", 40.0),
              "render: 120/1000 frames, 3.00 frames/s, ETA 4m53s");
    EXPECT_EQ(Progress::format("info", 10, 10, "objects", 2.0),
              "info: 10/10 objects, 5.00 objects/s, took 2s");
    EXPECT_EQ(Progress::format("x", 0, 5, "items", 1.0), "x: 0/5 items, 0.00 items/s, ETA ?");
}

TEST(Progress, Durations) {
    EXPECT_EQ(format_duration(12.4), "12s");
    EXPECT_EQ(format_duration(275), "4m35s");
    EXPECT_EQ(format_duration(7380), "2h03m");
}

}  // namespace
}  // namespace ov9d
