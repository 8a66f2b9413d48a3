// Whole folders as maps of relative path → bytes, for same-bytes tests of the generators.
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace ov9d::test {

// Every regular file below `root` (hidden ones too), relative path → bytes.
using Tree = std::map<std::string, std::string>;

inline std::string read_bytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

inline Tree read_tree(const std::filesystem::path& root) {
    Tree tree;
    std::error_code ec;
    if (!std::filesystem::is_directory(root, ec)) return tree;
    for (const auto& e : std::filesystem::recursive_directory_iterator(root))
        if (e.is_regular_file())
            tree[std::filesystem::relative(e.path(), root).generic_string()] = read_bytes(e.path());
    return tree;
}

// "" when equal; else the first differences, one a line.
inline std::string tree_differences(const Tree& want, const Tree& got) {
    std::ostringstream s;
    int n = 0;
    const auto note = [&](const std::string& line) {
        if (n++ < 20) s << line << "\n";
    };
    for (const auto& [path, bytes] : want) {
        const auto it = got.find(path);
        if (it == got.end())
            note("missing " + path);
        else if (it->second != bytes)
            note("differs " + path + " (" + std::to_string(bytes.size()) + " bytes, now " +
                 std::to_string(it->second.size()) + ")");
    }
    for (const auto& [path, bytes] : got)
        if (!want.count(path)) note("extra " + path);
    if (n > 20) s << "… " << n - 20 << " more\n";
    return s.str();
}

}  // namespace ov9d::test
