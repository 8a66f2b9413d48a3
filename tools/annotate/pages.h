// The review UI's pages, built into the binary from tools/annotate/pages/ (so the server serves
// these files and nothing else from disk).
#pragma once

#include <string>

namespace ov9d::annotate {

struct Page {
    const char* name = nullptr;          // "index.html", "object.js", …
    const char* content_type = nullptr;  // "text/html; charset=utf-8", …
    const char* body = nullptr;
};

// The page named `name`, or nullptr.
const Page* find_page(const std::string& name);

}  // namespace ov9d::annotate
