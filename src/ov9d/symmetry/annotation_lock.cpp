#include "ov9d/symmetry/annotation_lock.h"

#include <algorithm>
#include <cctype>

namespace ov9d {

bool is_annotation_name(const std::string& name) {
    if (name.empty() || name.size() > 200 || name[0] == '.') return false;
    return std::all_of(name.begin(), name.end(), [](unsigned char c) {
        return std::isalnum(c) || c == '_' || c == '-' || c == '.';
    });
}

}  // namespace ov9d
