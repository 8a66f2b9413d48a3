#include "ov9d/shard/split_filter.h"

#include "ov9d/core/error.h"
#include "ov9d/shard/splits.h"

namespace ov9d {

struct SplitFilterRule {
    SplitRule rule;
    Split split;
};

SplitFilter::SplitFilter() = default;

SplitFilter::SplitFilter(std::shared_ptr<const SplitFilterRule> rule,
                         std::map<int, std::string> categories)
    : rule_(std::move(rule)), categories_(std::move(categories)) {}

bool SplitFilter::keeps(const SceneData& scene, int im_id) const {
    if (!rule_) return true;
    std::vector<int> obj_ids;
    for (const SceneGtInstance& g : scene.instances(im_id)) obj_ids.push_back(g.obj_id);
    return rule_->rule.split_of(scene.name, im_id, obj_ids, categories_) == rule_->split;
}

SplitFilter make_split_filter(const std::string& splits_path, const std::string& split,
                              const DatasetObjects& objects) {
    if (splits_path.empty()) return SplitFilter();
    if (!is_split_name(split))
        throw Error(splits_path,
                    "--split \"" + split + "\" is not one of its splits: " + split_names());
    const Splits splits = read_splits_json(splits_path);
    std::map<int, std::string> categories;
    for (const auto& [obj_id, o] : objects.by_id) categories[obj_id] = o.info.category;
    return SplitFilter(std::make_shared<const SplitFilterRule>(
                           SplitFilterRule{SplitRule(splits), split_from_name(split)}),
                       std::move(categories));
}

}  // namespace ov9d
