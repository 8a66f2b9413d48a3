#include "ov9d/symmetry/cutoop_label.h"

#include <cmath>

#include "ov9d/core/error.h"
#include "ov9d/io/json_reader.h"
#include "ov9d/symmetry/rotation_group.h"

namespace ov9d {
namespace {

constexpr const char* kAxisNames[] = {"x", "y", "z"};
constexpr double kDeg = M_PI / 180;

AxisSymmetry parse_axis_symmetry(JsonReader& reader, const std::string& key) {
    const std::string v = reader.string(key, "none");
    for (AxisSymmetry s :
         {AxisSymmetry::None, AxisSymmetry::Any, AxisSymmetry::Half, AxisSymmetry::Quarter})
        if (v == axis_symmetry_name(s)) return s;
    reader.fail(key, "is '" + v + "', expected none, any, half or quarter");
}

int count(const CutoopSymLabel& l, AxisSymmetry s) {
    return (l.x == s) + (l.y == s) + (l.z == s);
}

int only_axis(const CutoopSymLabel& l, AxisSymmetry s) {
    for (int a = 0; a < 3; ++a)
        if (l.about(a) == s) return a;
    return -1;
}

Mat3 about_axis(int axis, double angle) {
    return axis_angle(Mat3::Identity().col(axis), angle);
}

// Turns by multiples of 90° about model axes are signed permutations: make them exactly that.
Mat3 exact(Mat3 R) {
    for (int k = 0; k < 9; ++k) R.data()[k] = std::round(R.data()[k]);
    return R;
}

// The group's rotations (with the identity) of a label without continuous axes.
std::vector<Mat3> discrete_rotations(const CutoopSymLabel& l) {
    std::vector<Mat3> generators;
    for (int a = 0; a < 3; ++a) {
        if (l.about(a) == AxisSymmetry::Half) generators.push_back(about_axis(a, M_PI));
        if (l.about(a) == AxisSymmetry::Quarter) generators.push_back(about_axis(a, M_PI / 2));
    }
    return rotation_group(generators);
}

// Whether the rotation R about the origin is among the object's symmetries (within 3° and 1% of
// its diameter: an axis beside the origin turns the origin away).
bool is_symmetry(const ObjectInfo& info, const Mat3& R) {
    const double tolerance_mm = 0.01 * std::max(info.diameter_mm, 1e-9);
    for (const RigidTransform& T : symmetry_transformations(info, 0.01))
        if (rotation_angle(T.R.transpose() * R) < 3 * kDeg && T.t.norm() < tolerance_mm)
            return true;
    return false;
}

}  // namespace

const char* axis_symmetry_name(AxisSymmetry s) {
    switch (s) {
        case AxisSymmetry::None:
            return "none";
        case AxisSymmetry::Any:
            return "any";
        case AxisSymmetry::Half:
            return "half";
        case AxisSymmetry::Quarter:
            return "quarter";
    }
    return "none";
}

// cutoop's own naming rules (SymLabel.__str__).
std::string CutoopSymLabel::name() const {
    const int n_any = count(*this, AxisSymmetry::Any);
    const int n_quarter = count(*this, AxisSymmetry::Quarter);
    const int n_half = count(*this, AxisSymmetry::Half);
    if (any || n_any > 1 || (n_any > 0 && n_quarter > 0)) return "any";
    if (n_any == 1) {
        const std::string axis = kAxisNames[only_axis(*this, AxisSymmetry::Any)];
        return axis + (n_half > 0 ? "-cylinder" : "-cone");
    }
    if (n_quarter > 1) return "cube";
    if (n_quarter == 1) {
        const std::string axis = kAxisNames[only_axis(*this, AxisSymmetry::Quarter)];
        return axis + (n_half > 0 ? "-square-tube" : "-square-pyramid");
    }
    if (n_half > 1) return "box";
    if (n_half == 1) return std::string(kAxisNames[only_axis(*this, AxisSymmetry::Half)]) + "-flip";
    return "none";
}

CutoopSymLabel cutoop_label_from_json(const Json& json, const std::string& source,
                                      const std::string& context) {
    JsonReader reader(json, source, UnknownKeys::Error, context);
    reader.expect_object();
    CutoopSymLabel l;
    l.any = reader.boolean("any", false);
    for (int a = 0; a < 3; ++a) l.about(a) = parse_axis_symmetry(reader, kAxisNames[a]);
    reader.finish();
    return l;
}

Json to_json(const CutoopSymLabel& l) {
    return {{"any", l.any},
            {"x", axis_symmetry_name(l.x)},
            {"y", axis_symmetry_name(l.y)},
            {"z", axis_symmetry_name(l.z)}};
}

CutoopSymLabel cutoop_label_of(const ObjectInfo& info, std::string* lost) {
    CutoopSymLabel label;
    std::string missing;
    auto note = [&missing](const std::string& what) {
        missing += (missing.empty() ? "" : "; ") + what;
    };
    const double offset_tolerance = 0.01 * std::max(info.diameter_mm, 1e-9);
    int continuous_axes = 0;
    for (const ContinuousSymmetry& s : info.symmetries_continuous) {
        int axis = -1;
        for (int a = 0; a < 3; ++a)
            if (std::abs(s.axis.normalized()[a]) > std::cos(1 * kDeg)) axis = a;
        const Vec3 off_axis = s.offset - s.offset.dot(s.axis.normalized()) * s.axis.normalized();
        if (axis < 0) {
            note("a continuous axis off the model axes");
        } else if (off_axis.norm() > offset_tolerance) {
            note(std::string("the continuous axis about ") + kAxisNames[axis] +
                 " does not pass through the origin");
        } else {
            label.about(axis) = AxisSymmetry::Any;
            ++continuous_axes;
        }
    }
    if (continuous_axes >= 2) {
        label = {true, AxisSymmetry::Any, AxisSymmetry::Any, AxisSymmetry::Any};
    } else {
        // Per axis, the largest of quarter and half that the symmetries contain.
        for (int a = 0; a < 3; ++a) {
            if (label.about(a) == AxisSymmetry::Any) continue;
            if (is_symmetry(info, about_axis(a, M_PI / 2)))
                label.about(a) = AxisSymmetry::Quarter;
            else if (is_symmetry(info, about_axis(a, M_PI)))
                label.about(a) = AxisSymmetry::Half;
        }
        // cutoop reads one continuous axis with a quarter as "any": keep it a cylinder.
        if (continuous_axes == 1)
            for (int a = 0; a < 3; ++a)
                if (label.about(a) == AxisSymmetry::Quarter) label.about(a) = AxisSymmetry::Half;
    }
    // Whatever the label's rotations do not hold of the object's discrete symmetries is lost
    // (a turn about another axis, or about an axis beside the origin).
    if (!label.any) {
        ObjectInfo said;
        said.diameter_mm = info.diameter_mm;
        bop_symmetries_of(label, &said.symmetries_discrete, &said.symmetries_continuous);
        int not_kept = 0;
        for (const RigidTransform& T : info.symmetries_discrete) {
            const bool at_origin = T.t.norm() < offset_tolerance;
            not_kept += !(at_origin && is_symmetry(said, T.R));
        }
        if (not_kept)
            note(std::to_string(not_kept) + " of " +
                 std::to_string(info.symmetries_discrete.size()) +
                 " discrete symmetries are not among the label's (90° and 180° turns about a "
                 "model axis through the origin)");
    }
    if (lost) *lost = missing;
    return label;
}

void bop_symmetries_of(const CutoopSymLabel& label, std::vector<RigidTransform>* discrete,
                       std::vector<ContinuousSymmetry>* continuous) {
    discrete->clear();
    continuous->clear();
    const std::string name = label.name();
    if (name == "any") {
        for (int a = 0; a < 3; ++a) continuous->push_back({Mat3::Identity().col(a), Vec3::Zero()});
        return;
    }
    const int any_axis = only_axis(label, AxisSymmetry::Any);
    if (any_axis >= 0) {
        continuous->push_back({Mat3::Identity().col(any_axis), Vec3::Zero()});
        if (count(label, AxisSymmetry::Half) > 0)
            discrete->push_back({exact(about_axis(any_axis == 1 ? 0 : 1, M_PI)), Vec3::Zero()});
        return;
    }
    const std::vector<Mat3> group = discrete_rotations(label);
    for (size_t i = 1; i < group.size(); ++i) {
        discrete->push_back({exact(group[i]), Vec3::Zero()});
    }
}

}  // namespace ov9d
