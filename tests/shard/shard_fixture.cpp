#include "shard_fixture.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "../cli/process_kill.h"
#include "../cli/run_cli.h"
#include "ov9d/shard/shard_sample.h"

namespace fs = std::filesystem;

namespace ov9d::test {
namespace {

const std::string kObjects = std::string(OV9D_SOURCE_DIR) + "/examples/objects";
const std::string kAnnotations = std::string(OV9D_SOURCE_DIR) + "/annotations";

std::string render(const std::string& tag, const std::vector<std::string>& args) {
    const std::string dir = make_temp_dir(tag);
    const std::string out = dir + "/dataset";
    std::vector<std::string> argv = args;
    for (std::string& a : argv)
        if (a == "{dir}") a = dir;
    argv.insert(argv.end(), {"--out", out});
    const CliResult r = run_ov9d_argv(argv);
    if (r.exit_code != 0)
        throw std::runtime_error("rendering the " + tag + " fixture failed: " + r.err);
    return out;
}

}  // namespace

const std::string& single_dataset() {
    static const std::string root = [] {
        const std::string dir = make_temp_dir("shard_recipe");
        write_text(dir + "/single.json",
                   R"({"views": 6, "camera": {"width": 160, "height": 120}, "spp": 2, )"
                   R"("rgb": "png", "seed": 11})");
        return render("shard_single", {"render", "single", "--objects", kObjects, "--recipe",
                                       dir + "/single.json", "--annotations", kAnnotations});
    }();
    return root;
}

const std::string& multi_dataset() {
    static const std::string root = [] {
        const std::string dir = make_temp_dir("shard_recipe");
        write_text(dir + "/multi.json",
                   R"({"scenes": 2, "images_per_folder": 3, "captures": {"count": 3}, )"
                   R"("camera": {"preset": "ycbv", "width": 320, "height": 240}, "spp": 2})");
        return render("shard_multi", {"render", "multi", "--objects", kObjects, "--recipe",
                                      dir + "/multi.json", "--annotations", kAnnotations});
    }();
    return root;
}

std::vector<std::string> shard_files(const std::string& folder) {
    std::vector<std::string> names;
    for (const fs::directory_entry& e : fs::directory_iterator(folder)) {
        int index = 0;
        if (parse_shard_file_name(e.path().filename().string(), &index))
            names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

std::vector<ShardMemberRecord> all_shard_members(const std::string& folder) {
    std::vector<ShardMemberRecord> records;
    const std::vector<std::string> names = shard_files(folder);
    for (size_t s = 0; s < names.size(); ++s)
        read_tar_members(folder + "/" + names[s], true, [&](const TarMember& m) {
            records.push_back({int(s), m});
        });
    return records;
}

}  // namespace ov9d::test
