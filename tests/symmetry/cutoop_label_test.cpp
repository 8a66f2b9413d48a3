// cutoop SymLabels both ways: every one of cutoop's standard labels turns into BOP symmetries and
// back into itself; an ov9d annotation that the label cannot say names what is lost.
#include "ov9d/symmetry/cutoop_label.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "ov9d/core/error.h"

namespace ov9d {
namespace {

CutoopSymLabel label(bool any, AxisSymmetry x, AxisSymmetry y, AxisSymmetry z) {
    CutoopSymLabel l;
    l.any = any;
    l.x = x;
    l.y = y;
    l.z = z;
    return l;
}

using A = AxisSymmetry;

// cutoop's STANDARD_SYMMETRY table: name → label, and the size of its discrete group.
const std::map<std::string, std::pair<CutoopSymLabel, int>>& standard() {
    static const std::map<std::string, std::pair<CutoopSymLabel, int>> table = {
        {"cube", {label(false, A::Quarter, A::Quarter, A::Quarter), 23}},
        {"box", {label(false, A::Half, A::Half, A::Half), 3}},
        {"none", {label(false, A::None, A::None, A::None), 0}},
        {"x-flip", {label(false, A::Half, A::None, A::None), 1}},
        {"z-flip", {label(false, A::None, A::None, A::Half), 1}},
        {"y-square-tube", {label(false, A::Half, A::Quarter, A::Half), 7}},
        {"z-square-pyramid", {label(false, A::None, A::None, A::Quarter), 3}},
        {"y-cylinder", {label(false, A::Half, A::Any, A::Half), 1}},
        {"z-cone", {label(false, A::None, A::None, A::Any), 0}},
        {"any", {label(true, A::Any, A::Any, A::Any), 0}},
    };
    return table;
}

ObjectInfo info_of(const CutoopSymLabel& l) {
    ObjectInfo info;
    info.diameter_mm = 100;
    bop_symmetries_of(l, &info.symmetries_discrete, &info.symmetries_continuous);
    return info;
}

TEST(CutoopLabel, StandardLabelsHaveCutoopsNames) {
    for (const auto& [name, entry] : standard()) EXPECT_EQ(entry.first.name(), name);
}

TEST(CutoopLabel, StandardLabelsRoundTripThroughBopSymmetries) {
    for (const auto& [name, entry] : standard()) {
        SCOPED_TRACE(name);
        const ObjectInfo info = info_of(entry.first);
        EXPECT_EQ(static_cast<int>(info.symmetries_discrete.size()), entry.second);
        for (const RigidTransform& T : info.symmetries_discrete) {
            EXPECT_NEAR((T.R.transpose() * T.R - Mat3::Identity()).norm(), 0, 1e-12);
            for (int k = 0; k < 9; ++k)  // exact signed permutations, as BOP files print them
                EXPECT_EQ(T.R.data()[k], std::round(T.R.data()[k]));
        }
        std::string lost;
        const CutoopSymLabel back = cutoop_label_of(info, &lost);
        EXPECT_EQ(back.name(), name);
        EXPECT_EQ(lost, "");
    }
}

TEST(CutoopLabel, SaysWhatItCannotExpress) {
    ObjectInfo info;
    info.diameter_mm = 100;
    // A hexagonal prism about z: 6-fold about z and six flips; cutoop keeps the box's half turns.
    for (int k = 1; k < 6; ++k)
        info.symmetries_discrete.push_back({axis_angle(Vec3::UnitZ(), M_PI * k / 3), Vec3::Zero()});
    for (int k = 0; k < 6; ++k)
        info.symmetries_discrete.push_back(
            {axis_angle(Vec3(std::cos(M_PI * k / 6), std::sin(M_PI * k / 6), 0), M_PI),
             Vec3::Zero()});
    std::string lost;
    const CutoopSymLabel l = cutoop_label_of(info, &lost);
    EXPECT_EQ(l.name(), "box");
    EXPECT_NE(lost.find("8 of 11 discrete symmetries"), std::string::npos) << lost;

    // A continuous axis off the model axes cannot be said at all.
    ObjectInfo tilted;
    tilted.diameter_mm = 100;
    tilted.symmetries_continuous.push_back({Vec3(1, 1, 0).normalized(), Vec3::Zero()});
    EXPECT_EQ(cutoop_label_of(tilted, &lost).name(), "none");
    EXPECT_NE(lost.find("off the model axes"), std::string::npos) << lost;

    // Nor one beside the origin (cutoop's axes pass through it).
    ObjectInfo offset;
    offset.diameter_mm = 100;
    offset.symmetries_continuous.push_back({Vec3::UnitZ(), Vec3(5, 0, 0)});
    EXPECT_EQ(cutoop_label_of(offset, &lost).name(), "none");
    EXPECT_NE(lost.find("does not pass through the origin"), std::string::npos) << lost;
}

TEST(CutoopLabel, ReadsStrictJson) {
    const Json ok = Json::parse(R"({"any": false, "x": "half", "y": "any", "z": "half"})");
    EXPECT_EQ(cutoop_label_from_json(ok, "meta.json", "mug_001").name(), "y-cylinder");
    EXPECT_EQ(to_json(cutoop_label_from_json(ok, "meta.json", "mug_001")), ok);
    for (const char* bad : {R"({"any": false, "x": "third"})", R"({"anny": true})", R"([1])"}) {
        SCOPED_TRACE(bad);
        EXPECT_THROW(cutoop_label_from_json(Json::parse(bad), "meta.json", "mug_001"), Error);
    }
    try {
        cutoop_label_from_json(Json::parse(R"({"x": "third"})"), "meta.json", "mug_001");
        ADD_FAILURE() << "accepted";
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), "meta.json");
        EXPECT_NE(e.reason().find("'third', expected none, any, half or quarter"),
                  std::string::npos)
            << e.reason();
    }
}

}  // namespace
}  // namespace ov9d
