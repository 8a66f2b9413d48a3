// Which images `ov9d shard --splits splits.json --split NAME` takes: those splits.json puts in
// NAME (shard/splits.h), decided from each image's instances, so it needs no file beyond the
// scene's annotations already in memory.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "ov9d/shard/dataset_objects.h"
#include "ov9d/shard/scene_data.h"

namespace ov9d {

struct SplitFilterRule;

class SplitFilter {
  public:
    SplitFilter();  // keeps everything
    SplitFilter(std::shared_ptr<const SplitFilterRule> rule, std::map<int, std::string> categories);
    bool keeps(const SceneData& scene, int im_id) const;

  private:
    std::shared_ptr<const SplitFilterRule> rule_;
    std::map<int, std::string> categories_;  // obj_id →
};

// No filter when `splits_path` is ""; else reads it (ov9d::Error naming it when malformed) and
// checks that `split` is one of its split names.
SplitFilter make_split_filter(const std::string& splits_path, const std::string& split,
                              const DatasetObjects& objects);

}  // namespace ov9d
