// `ov9d vis --dataset D [--pred P] --out DIR`: boxes over the RGB and NOCS maps side by side.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "ov9d/eval/visualize.h"

namespace ov9d::cli {

void add_vis_command(CLI::App& app, Action* action) {
    auto job = std::make_shared<VisJob>();
    CLI::App* cmd = app.add_subcommand(
        "vis",
        "Draw the ground-truth 3D boxes (green) and predicted ones (blue), with their axes (x "
        "red, y green, z blue), over chosen images, beside the ground-truth and predicted NOCS "
        "maps; and a contact sheet per scene.");
    cmd->footer(
        "\nWrites OUT/<split>/<scene>/<im_id>.png and OUT/<split>/<scene>/contact_sheet.png. "
        "Without --pred-nocs the predicted NOCS panel shows the NOCS the predicted pose implies "
        "for the observed depth.\n\n"
        "Examples:\n"
        "  ov9d vis --dataset /tmp/oo3d9d_single --out vis_truth\n"
        "  ov9d vis --dataset /tmp/oo3d9d_single --pred pca.json --out vis_pca --max-images 4\n"
        "  ov9d vis --dataset /tmp/oo3d9d_single --pred net.json --pred-nocs net_out/ "
        "--scenes bottle_001_000 --im-ids 0,5 --out vis_net");
    cmd->add_option("--dataset", job->dataset, "dataset root")->required();
    cmd->add_option("--pred", job->predictions, "predictions.json");
    cmd->add_option("--pred-nocs", job->pred_nocs,
                    "predicted NOCS folder (as ov9d estimate's --nocs)");
    cmd->add_option("--out", job->out, "output folder (created)")->required();
    cmd->add_option("--scenes", job->scenes, "scene folder names (default: all)")->delimiter(',');
    cmd->add_option("--im-ids", job->im_ids, "image ids (default: the first --max-images)")
        ->delimiter(',');
    cmd->add_option("--max-images", job->max_images, "images per scene")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->callback([job, action] {
        *action = [job] {
            const VisReport r = visualize_dataset(*job);
            std::printf("vis: %d images -> %s\n", r.images, job->out.c_str());
            for (const std::string& s : r.contact_sheets)
                std::printf("  contact sheet: %s\n", s.c_str());
            return 0;
        };
    });
}

}  // namespace ov9d::cli
