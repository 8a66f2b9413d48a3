#include "ov9d/mesh/xml_root_attribute.h"

#include <fstream>

namespace ov9d {

namespace {

bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

bool starts_with_at(std::string_view text, std::size_t at, std::string_view prefix) {
    return text.size() >= at && text.size() - at >= prefix.size() &&
           text.compare(at, prefix.size(), prefix) == 0;
}

}  // namespace

XmlRootAttribute read_xml_root_attribute(std::string_view text, std::string_view root_name,
                                         std::string_view attribute) {
    XmlRootAttribute out;
    const std::size_t n = text.size();
    std::size_t i = starts_with_at(text, 0, "\xEF\xBB\xBF") ? 3 : 0;
    auto skip_space = [&] {
        while (i < n && is_space(text[i])) ++i;
    };
    auto skip_past = [&](std::string_view end) {
        const std::size_t at = text.find(end, i);
        if (at == std::string_view::npos) return false;
        i = at + end.size();
        return true;
    };

    // The prolog, up to the first element.
    for (;;) {
        skip_space();
        if (i >= n || text[i] != '<') return out;
        if (starts_with_at(text, i, "<?")) {
            i += 2;
            if (!skip_past("?>")) return out;
        } else if (starts_with_at(text, i, "<!--")) {
            i += 4;
            if (!skip_past("-->")) return out;
        } else if (starts_with_at(text, i, "<!")) {
            // DOCTYPE: its internal subset in [...] may hold '>' of its own, and so may quotes.
            i += 2;
            int depth = 0;
            char quote = 0;
            for (; i < n; ++i) {
                const char c = text[i];
                if (quote != 0) {
                    if (c == quote) quote = 0;
                } else if (c == '"' || c == '\'') {
                    quote = c;
                } else if (c == '[') {
                    ++depth;
                } else if (c == ']') {
                    if (depth > 0) --depth;
                } else if (c == '>' && depth == 0) {
                    break;
                }
            }
            if (i >= n) return out;
            ++i;
        } else {
            break;
        }
    }

    // The root's start tag.
    ++i;
    const std::size_t name_start = i;
    while (i < n && !is_space(text[i]) && text[i] != '>' && text[i] != '/') ++i;
    if (i >= n || text.substr(name_start, i - name_start) != root_name) return out;
    std::optional<std::string> value;
    for (;;) {
        skip_space();
        if (i >= n) return out;
        if (text[i] == '>' || starts_with_at(text, i, "/>")) break;
        const std::size_t key_start = i;
        while (i < n && !is_space(text[i]) && text[i] != '=' && text[i] != '>' && text[i] != '/')
            ++i;
        const std::string_view key = text.substr(key_start, i - key_start);
        if (key.empty()) return out;
        skip_space();
        if (i >= n || text[i] != '=') return out;
        ++i;
        skip_space();
        if (i >= n || (text[i] != '"' && text[i] != '\'')) return out;
        const char quote = text[i++];
        const std::size_t close = text.find(quote, i);
        if (close == std::string_view::npos) return out;
        // A repeated attribute is not XML; the first one is kept.
        if (key == attribute && !value) value = std::string(text.substr(i, close - i));
        i = close + 1;
    }
    out.root_found = true;
    out.value = std::move(value);
    return out;
}

std::string read_file_head(const std::string& path, std::size_t max_bytes) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return "";
    std::string head(max_bytes, '\0');
    in.read(head.data(), static_cast<std::streamsize>(max_bytes));
    head.resize(static_cast<std::size_t>(in.gcount()));
    return head;
}

}  // namespace ov9d
