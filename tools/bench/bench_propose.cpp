// bench_propose: seconds per object of `ov9d annotate propose` (symmetry proposals) on meshes of
// about 100k triangles, the size of an OmniObject3D scan, on all cores. The meshes cover the
// search's paths: an asymmetric scan (the bunny, subdivided), a continuous one (the torus,
// subdivided), a discrete one (an 8-fold prism) and an isotropic one whose axes the covariance
// cannot give (a bumpy sphere: the sphere of directions is searched). Loading is timed apart.
// There is no reference tool to compare with: symmetry labels are made by hand today.
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench_timing.h"
#include "ov9d/mesh/load_mesh.h"
#include "ov9d/mesh/model.h"
#include "ov9d/symmetry/symmetry_proposal.h"
#include "symmetry/procedural_meshes.h"
#include "synthetic_mesh.h"

namespace ov9d::bench {
namespace {

struct Case {
    std::string name;
    Mesh mesh;
    double load_s = 0;
};

Case loaded(const std::string& name, const std::string& file, double mm_per_unit, int k) {
    const Clock::time_point start = Clock::now();
    const std::string path = OV9D_SOURCE_DIR "/tests/data/meshes/" + file;
    Model m = mm_per_unit > 0 ? load_model(path, {mm_per_unit, "bench"}) : load_model(path);
    const double load_s = seconds_since(start);
    return {name, symmetry_test::subdivided(m.mesh, k), load_s};
}

std::vector<Case> cases() {
    std::vector<Case> c;
    c.push_back(loaded("bunny ×9 (none)", "bunny.ply", 1000, 3));
    c.push_back(loaded("torus ×16 (continuous)", "torus.STL", 0, 4));
    c.push_back({"8-fold prism (discrete)",
                 symmetry_test::subdivided(symmetry_test::prism(8, 40, 70), 9), 0});
    c.push_back({"bumpy sphere (isotropic)", bumpy_sphere(158, 320, 60), 0});
    return c;
}

}  // namespace
}  // namespace ov9d::bench

int main(int argc, char** argv) {
    using namespace ov9d;
    using namespace ov9d::bench;
    CLI::App app("bench_propose: symmetry proposal seconds per ~100k-triangle object");
    int runs = 3;
    app.add_option("--runs", runs, "timed runs per mesh (median)");
    CLI11_PARSE(app, argc, argv);

    Table table({"mesh", "triangles", "load s", "propose s (median)", "rotations scored", "class"});
    const OthersLoad others;
    for (Case& c : cases()) {
        const double diameter_mm = diameter(c.mesh.positions);
        SymmetryProposal p;
        const RunTimes t = time_repeated([&] { p = propose_symmetries(c.mesh, diameter_mm, 7); },
                                         0.0, runs, false);
        const std::string cls = std::string(symmetry_class_name(p.symmetry_class)) +
                                (p.approximate ? ", approximate" : "");
        table.add({c.name, std::to_string(c.mesh.triangles.size()), fmt(c.load_s, 2),
                   fmt(t.median(), 3), std::to_string(p.rotations_scored), cls});
        print_bench_line("propose", {{"mesh", c.name},
                                     {"triangles", std::to_string(c.mesh.triangles.size())},
                                     {"seconds", fmt(t.median(), 4)},
                                     {"class", cls}});
    }
    table.print();
    std::printf("\nother processes used %.0f%% of the CPUs meanwhile; load average %.2f\n",
                others.percent(), load_average_1min());
    return 0;
}
