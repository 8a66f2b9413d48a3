// libFuzzer target: any bytes as an AMF file's head give an answer from read_xml_root_attribute(),
// never a crash or a read outside them; a value only comes with the root's whole start tag.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "ov9d/mesh/xml_root_attribute.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const ov9d::XmlRootAttribute unit = ov9d::read_xml_root_attribute(text, "amf", "unit");
    if (unit.value && (!unit.root_found || unit.value->size() > size)) __builtin_trap();
    return 0;
}
