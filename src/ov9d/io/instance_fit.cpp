#include "ov9d/io/instance_fit.h"

#include <array>
#include <utility>

namespace ov9d {
namespace {

// Names are written to files: never rename one, only add.
constexpr std::array<std::pair<FitStatus, const char*>, kFitStatusCount> kNames = {{
    {FitStatus::Ok, "ok"},
    {FitStatus::UnreadableImage, "unreadable_image"},
    {FitStatus::ImageSizeMismatch, "image_size_mismatch"},
    {FitStatus::NoPredictionFile, "no_prediction_file"},
    {FitStatus::BadPrediction, "bad_prediction"},
    {FitStatus::EmptyMask, "empty_mask"},
    {FitStatus::NoDepth, "no_depth"},
    {FitStatus::NonfiniteNocs, "nonfinite_nocs"},
    {FitStatus::NoNocs, "no_nocs"},
    {FitStatus::TooFewPoints, "too_few_points"},
    {FitStatus::DegeneratePoints, "degenerate_points"},
    {FitStatus::NoConsensus, "no_consensus"},
    {FitStatus::Other, "other"},
}};

}  // namespace

const char* fit_status_name(FitStatus status) {
    for (const auto& [s, name] : kNames)
        if (s == status) return name;
    return "other";
}

FitStatus fit_status_from_name(const std::string& name) {
    for (const auto& [s, n] : kNames)
        if (name == n) return s;
    return FitStatus::Other;
}

}  // namespace ov9d
