#include "ov9d/symmetry/annotation_review.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "ov9d/core/error.h"
#include "ov9d/io/json_reader.h"
#include "ov9d/symmetry/rotation_group.h"

namespace ov9d {
namespace {

constexpr size_t kMaxGroup = 120;

// A 180° turn across `axis`: about a model axis perpendicular to it if there is one (reads best
// in the file), else about any perpendicular.
Mat3 flip_across(const Vec3& axis) {
    for (int a = 0; a < 3; ++a) {
        const Vec3 model_axis = Mat3::Identity().col(a);
        if (std::abs(model_axis.dot(axis)) < 1e-6) return axis_angle(model_axis, M_PI);
    }
    const Vec3 helper = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    return axis_angle(axis.cross(helper), M_PI);
}

// Turns that are exactly signed permutations print as 0, 1 and -1.
Mat3 cleaned(Mat3 R) {
    for (int k = 0; k < 9; ++k) {
        const double r = std::round(R.data()[k]);
        if (std::abs(R.data()[k] - r) < 1e-12) R.data()[k] = r;
    }
    return R;
}

std::vector<ReviewAxis> read_axes(JsonReader& edit) {
    std::vector<ReviewAxis> axes;
    for (JsonReader& a : edit.elements("axes")) {
        ReviewAxis axis;
        axis.axis = a.vec3("axis");
        if (!(axis.axis.norm() > 1e-9)) a.fail("axis", "is zero");
        axis.axis.normalize();
        axis.order = a.integer("order");
        if (axis.order != 0 && (axis.order < 2 || axis.order > 12))
            a.fail("order",
                   "is " + std::to_string(axis.order) + ", expected 0 (continuous) or 2 to 12");
        axis.flip = a.boolean("flip", false);
        if (axis.flip && axis.order != 0)
            a.fail("flip", "applies to a continuous axis (order 0) only");
        axes.push_back(axis);
    }
    if (axes.empty()) edit.fail("axes", "is empty: an edit gives the axes (reject says 'none')");
    return axes;
}

}  // namespace

void symmetries_from_axes(const std::vector<ReviewAxis>& axes, const Vec3& offset_mm,
                          const std::string& source, std::vector<RigidTransform>* discrete,
                          std::vector<ContinuousSymmetry>* continuous) {
    discrete->clear();
    continuous->clear();
    auto about_offset = [&](const Mat3& R) { return RigidTransform{R, offset_mm - R * offset_mm}; };
    std::vector<const ReviewAxis*> continuous_axes;
    std::vector<Mat3> generators;
    for (const ReviewAxis& a : axes) {
        if (!(a.axis.norm() > 1e-9)) throw Error(source, "an axis is zero");
        if (a.order == 0)
            continuous_axes.push_back(&a);
        else if (a.order < 2 || a.order > 12)
            throw Error(source, "order " + std::to_string(a.order) + " is outside 2 to 12");
        else
            generators.push_back(axis_angle(a.axis, 2 * M_PI / a.order));
    }
    if (continuous_axes.size() >= 2) {  // every rotation: BOP lists the model's axes
        for (int k = 0; k < 3; ++k) continuous->push_back({Mat3::Identity().col(k), offset_mm});
        return;
    }
    if (continuous_axes.size() == 1) {
        const Vec3 axis = continuous_axes[0]->axis.normalized();
        bool flip = continuous_axes[0]->flip;
        // A 2-fold axis across the continuous one is its flip; any other n-fold axis beside a
        // continuous one would make every rotation hold, or is a mistake: say so.
        for (const ReviewAxis& a : axes) {
            if (a.order == 0) continue;
            if (a.order == 2 && std::abs(a.axis.normalized().dot(axis)) < std::sin(M_PI / 180))
                flip = true;
            else
                throw Error(source, "a " + std::to_string(a.order) +
                                        "-fold axis beside a continuous one: only a 2-fold axis "
                                        "perpendicular to it (its flip) can stand there");
        }
        continuous->push_back({axis, offset_mm});
        if (flip) discrete->push_back(about_offset(cleaned(flip_across(axis))));
        return;
    }
    const std::vector<Mat3> group = rotation_group(generators, 0.02, kMaxGroup + 1);
    if (group.size() > kMaxGroup)
        throw Error(source, "these axes generate more than " + std::to_string(kMaxGroup) +
                                " rotations: they are not the axes of one finite group");
    for (size_t i = 1; i < group.size(); ++i) discrete->push_back(about_offset(cleaned(group[i])));
}

std::vector<ReviewAxis> review_axes_of(const SymmetryAnnotation& a) {
    std::vector<ReviewAxis> axes;
    if (a.symmetries_continuous.size() >= 2) {
        axes.push_back({Vec3::UnitZ(), 0, false});
        axes.push_back({Vec3::UnitX(), 0, false});
        return axes;
    }
    if (a.symmetries_continuous.size() == 1) {
        axes.push_back(
            {a.symmetries_continuous[0].axis.normalized(), 0, !a.symmetries_discrete.empty()});
        return axes;
    }
    // Each discrete axis with its smallest turn: 2π / order.
    for (const RigidTransform& T : a.symmetries_discrete) {
        const Eigen::AngleAxisd aa(T.R);
        if (aa.angle() < 1e-6) continue;
        const int order = static_cast<int>(std::lround(2 * M_PI / aa.angle()));
        bool known = false;
        for (ReviewAxis& r : axes)
            if (std::abs(r.axis.dot(aa.axis())) > std::cos(M_PI / 180)) {
                r.order = std::max(r.order, order);
                known = true;
            }
        if (!known) axes.push_back({aa.axis(), order, false});
    }
    std::stable_sort(axes.begin(), axes.end(),
                     [](const ReviewAxis& x, const ReviewAxis& y) { return x.order > y.order; });
    return axes;
}

// Where an edit's axes pass: through the current symmetries' axis point, or the proposer's
// centroid, or the origin.
static Vec3 edit_offset(const SymmetryAnnotation& current) {
    if (!current.symmetries_continuous.empty()) return current.symmetries_continuous[0].offset;
    if (!current.symmetries_discrete.empty()) {
        // The fixed point of p ↦ R p + t nearest the origin.
        const RigidTransform& T = current.symmetries_discrete[0];
        const Eigen::AngleAxisd aa(T.R);
        const Mat3 A = Mat3::Identity() - T.R + aa.axis() * aa.axis().transpose();
        return A.colPivHouseholderQr().solve(T.t);
    }
    if (current.proposal && !current.proposal->axes.empty())
        return current.proposal->axes[0].offset_mm;
    return Vec3::Zero();
}

SymmetryAnnotation apply_review(const SymmetryAnnotation& current, const Json& body,
                                const std::string& source, const std::string& at) {
    JsonReader reader(body, source, UnknownKeys::Error, "", "a review has action, by, note, edit");
    reader.expect_object();
    SymmetryAnnotation next = current;
    const std::string action = reader.string("action");
    next.status_by = reader.string("by", "reviewer");
    if (next.status_by.empty() || next.status_by.size() > 100)
        reader.fail("by", "must name the reviewer in 1 to 100 characters");
    if (reader.has("note")) next.note = reader.string("note");
    if (action == "accept") {
        next.status = AnnotationStatus::Accepted;
    } else if (action == "reject") {
        next.status = AnnotationStatus::Rejected;
    } else if (action == "edit") {
        JsonReader edit = reader.child("edit");
        if (!reader.has("edit")) reader.fail("edit", "is missing: an edit gives the axes");
        const std::vector<ReviewAxis> axes = read_axes(edit);
        next.approximate = edit.boolean("approximate", false);
        symmetries_from_axes(axes, edit_offset(current), source, &next.symmetries_discrete,
                             &next.symmetries_continuous);
        next.status = AnnotationStatus::Edited;
    } else {
        reader.fail("action", "is '" + action + "', expected accept, reject or edit");
    }
    if (action != "edit" && reader.has("edit"))
        reader.fail("edit", "applies to action 'edit' only");
    reader.finish();
    next.status_at = at;
    next.revision = current.revision + 1;
    return next;
}

}  // namespace ov9d
