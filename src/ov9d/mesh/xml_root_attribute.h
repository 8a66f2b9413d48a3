// One attribute of an XML document's root element, for the unit that AMF files declare on <amf>
// and assimp does not pass on. Not an XML parser: it skips the prolog (declaration, comments,
// processing instructions, DOCTYPE) and reads the root's start tag, nothing after it.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace ov9d {

struct XmlRootAttribute {
    bool root_found = false;           // the first element is <root_name ...>, read to its end
    std::optional<std::string> value;  // as written, entity references undecoded
};

// Safe on any bytes: bounded by `text`, no recursion, no allocation beyond the value.
XmlRootAttribute read_xml_root_attribute(std::string_view text, std::string_view root_name,
                                         std::string_view attribute);

// The first `max_bytes` of a file (fewer if it is shorter), or "" if it cannot be read.
std::string read_file_head(const std::string& path, std::size_t max_bytes);

}  // namespace ov9d
