// bench_physics: seconds of physics per multi-object scene. 20 of the repository's test meshes
// (fuze, Duck, bunny, 3 teapots, 14 cylinders) placed without overlap in ±300 × ±300 × [0, 600]
// mm above the floor's centre and settled with BlenderProc's BOP-challenge settings; one scene per
// seed. Placement, collision shapes and settling are timed apart; physics runs on one thread.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <Eigen/Geometry>

#include "bench_timing.h"
#include "ov9d/core/log.h"
#include "ov9d/core/rng.h"
#include "ov9d/mesh/load_mesh.h"
#include "ov9d/physics/collision_shape.h"
#include "ov9d/physics/placement.h"
#include "ov9d/physics/settle.h"

namespace ov9d::bench {
namespace {

struct Options {
    int scenes = 10;
    int objects = 20;
    int first_seed = 1;
};

struct SceneMeshes {
    std::vector<std::unique_ptr<Model>> models;
    std::vector<PhysicsBody> bodies;
};

SceneMeshes load_meshes(int objects) {
    SceneMeshes s;
    const std::string dir = OV9D_SOURCE_DIR "/tests/data/meshes/";
    // Sizes household objects have: the bottle and the bunny in metres, the duck at 100 mm per
    // unit (165 mm), the teapot doubled (126 mm), the cylinder 20 × 20 × 80 mm.
    const struct {
        const char* file;
        double mm_per_unit;
        int copies;
    } kinds[] = {{"fuze.obj", 1000, 1},
                 {"Duck.glb", 100, 1},
                 {"bunny.ply", 1000, 1},
                 {"teapot.stl", 2, 3},
                 {"cylinder.stl", 10, objects}};
    const LogSink quiet = set_log_sink([](const std::string&) {});  // Duck's unit override
    for (const auto& k : kinds) {
        s.models.push_back(std::make_unique<Model>(
            load_model(dir + k.file, UnitRequest{k.mm_per_unit, "--scale-to-mm"})));
        for (int c = 0; c < k.copies && int(s.bodies.size()) < objects; ++c) {
            PhysicsBody body;
            body.name = std::string(k.file) + "#" + std::to_string(c);
            body.mesh = &s.models.back()->mesh;
            s.bodies.push_back(body);
        }
    }
    set_log_sink(quiet);
    return s;
}

// Uniform rotations (normalised Gaussian quaternions) and positions in the drop box.
RigidTransform sample_drop_pose(std::uint64_t seed, int body, int attempt) {
    Rng rng(seed, RngPurpose::Layout, std::uint64_t(body), std::uint64_t(attempt));
    const Eigen::Quaterniond q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
    RigidTransform pose;
    pose.R = q.normalized().toRotationMatrix();
    pose.t = Vec3(rng.uniform(-300, 300), rng.uniform(-300, 300), rng.uniform(0, 600));
    return pose;
}

struct SceneTimes {
    double place_s = 0, hulls_s = 0, settle_s = 0;
    SettleResult result;
};

SceneTimes run_scene(SceneMeshes& s, std::uint64_t seed) {
    SceneTimes t;
    auto start = Clock::now();
    const std::vector<RigidTransform> poses = place_without_overlap(
        s.bodies, Room{}, [&](int b, int a) { return sample_drop_pose(seed, b, a); }, 1000);
    t.place_s = seconds_since(start);
    for (std::size_t i = 0; i < poses.size(); ++i) s.bodies[i].world_from_model = poses[i];
    start = Clock::now();
    std::string why_not;
    for (const PhysicsBody& b : s.bodies) collision_hull(*b.mesh, 1, &why_not);
    t.hulls_s = seconds_since(start);  // settle() builds them again, inside settle_s
    start = Clock::now();
    t.result = settle(s.bodies, Room{}, PhysicsSettings{});
    t.settle_s = seconds_since(start);
    return t;
}

int run(const Options& opt) {
    SceneMeshes meshes = load_meshes(opt.objects);
    Table table({"seed", "place s", "hulls s", "settle s", "simulated s",
                 "settle s per simulated s", "at rest", "in room", "exploded"});
    std::vector<double> settle_s, place_s, simulated_s, per_simulated_s;
    OthersLoad others;
    for (int k = 0; k < opt.scenes; ++k) {
        const int seed = opt.first_seed + k;
        const SceneTimes t = run_scene(meshes, seed);
        const int in_room = int(std::count(t.result.in_room.begin(), t.result.in_room.end(), true));
        table.add({std::to_string(seed), fmt(t.place_s), fmt(t.hulls_s), fmt(t.settle_s),
                   fmt(t.result.simulated_s), fmt(t.settle_s / t.result.simulated_s),
                   t.result.at_rest ? "yes" : "no", std::to_string(in_room),
                   t.result.exploded ? "yes" : "no"});
        settle_s.push_back(t.settle_s);
        place_s.push_back(t.place_s);
        simulated_s.push_back(t.result.simulated_s);
        per_simulated_s.push_back(t.settle_s / t.result.simulated_s);
    }
    const auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    };
    table.print();
    std::printf(
        "\n%d scenes of %d objects: physics (place + settle) %.3f s per scene (median), settle "
        "%.3f s (max %.3f), place %.3f s, %.1f s simulated, %.3f s per simulated s; others used "
        "%.0f%% of the CPUs\n",
        opt.scenes, opt.objects, median(place_s) + median(settle_s), median(settle_s),
        *std::max_element(settle_s.begin(), settle_s.end()), median(place_s), median(simulated_s),
        median(per_simulated_s), others.percent());
    print_bench_line("physics", {{"objects", std::to_string(opt.objects)},
                                 {"scenes", std::to_string(opt.scenes)},
                                 {"settle_s", fmt(median(settle_s))},
                                 {"place_s", fmt(median(place_s))},
                                 {"simulated_s", fmt(median(simulated_s))},
                                 {"settle_per_simulated_s", fmt(median(per_simulated_s))},
                                 {"others_pct", fmt(others.percent())}});
    return 0;
}

}  // namespace
}  // namespace ov9d::bench

int main(int argc, char** argv) {
    ov9d::bench::Options opt;
    CLI::App app("bench_physics: seconds of physics per scene of test meshes");
    app.add_option("--scenes", opt.scenes, "scenes (one seed each)")->capture_default_str();
    app.add_option("--objects", opt.objects, "objects per scene")->capture_default_str();
    app.add_option("--first-seed", opt.first_seed, "seed of the first scene")
        ->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    return ov9d::bench::run(opt);
}
