// libFuzzer target: any bytes as a review request body (the annotation server's PUT) and as a
// cutoop SymLabel give a result or an ov9d::Error; an accepted review's annotation is one the
// annotation reader takes back unchanged.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ov9d/core/error.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/symmetry/annotation_review.h"
#include "ov9d/symmetry/cutoop_label.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    ov9d::Json body;
    try {
        body = ov9d::parse_json(text, "body");
    } catch (const ov9d::Error&) {
        return 0;
    }
    ov9d::SymmetryAnnotation current;
    current.name = "can_001";
    current.status = ov9d::AnnotationStatus::Proposed;
    try {
        const ov9d::SymmetryAnnotation next =
            ov9d::apply_review(current, body, "body", "2026-12-17T02:00:00Z");
        const ov9d::Json json = ov9d::to_json(next);
        if (ov9d::to_json(ov9d::symmetry_annotation_from_json(json, "saved", "can_001")) != json)
            __builtin_trap();
        if (next.revision != 1) __builtin_trap();
    } catch (const ov9d::Error&) {
    }
    try {
        const ov9d::CutoopSymLabel label = ov9d::cutoop_label_from_json(body, "body", "label");
        if (ov9d::to_json(label) != ov9d::to_json(ov9d::cutoop_label_from_json(
                                        ov9d::to_json(label), "again", "label")))
            __builtin_trap();
    } catch (const ov9d::Error&) {
    }
    return 0;
}
