// Reading a CheckReport in tests: the findings of one check, and the whole report as printed.
#pragma once

#include <string>
#include <vector>

#include "ov9d/check/dataset_check.h"

namespace ov9d::test {

// The findings of `check` (any severity) in the report.
inline std::vector<Finding> of_check(const CheckReport& r, const std::string& check) {
    std::vector<Finding> out;
    for (const Finding& f : r.findings)
        if (f.check == check) out.push_back(f);
    return out;
}

// Every finding as `ov9d check` prints it, one a line.
inline std::string all_lines(const CheckReport& r) {
    std::string text;
    for (const Finding& f : r.findings) text += format_finding(f) + "\n";
    return text;
}

}  // namespace ov9d::test
