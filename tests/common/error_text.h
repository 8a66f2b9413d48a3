// What a call throws, as the CLI would print it after "error: " ("(no error)" when it returns).
#pragma once

#include <functional>
#include <string>

#include "ov9d/core/error.h"

namespace ov9d::test {

inline std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace ov9d::test
