// bench_physics: seconds of physics per multi-object scene. 20 of the repository's test meshes
// (fuze, Duck, bunny, 3 teapots, 14 cylinders) placed without overlap in ±300 × ±300 × [0, 600]
// mm above the floor's centre and settled with BlenderProc's BOP-challenge settings; one scene per
// seed. Placement, collision shapes and settling are timed apart; physics runs on one thread.
// Beside it, in the same run, Blender's rigid-body world (blender_physics.py) on each scene: the
// same hulls, starting poses, room and settings, baked for as many seconds as ov9d simulated.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <Eigen/Geometry>

#include "bench_timing.h"
#include "blender_process.h"
#include "ov9d/core/log.h"
#include "ov9d/core/rng.h"
#include "ov9d/io/bop_json.h"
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
    std::string blender = "blender";
    std::string blender_script = OV9D_SOURCE_DIR "/tools/bench/blender_physics.py";
    std::string work_dir = "/tmp/ov9d_bench_physics";
    bool no_blender = false;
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
    // One draw a statement: a call's arguments have no evaluation order.
    const double w = rng.normal(), x = rng.normal(), y = rng.normal(), z = rng.normal();
    const Eigen::Quaterniond q(w, x, y, z);
    RigidTransform pose;
    pose.R = q.normalized().toRotationMatrix();
    const double tx = rng.uniform(-300, 300), ty = rng.uniform(-300, 300), tz = rng.uniform(0, 600);
    pose.t = Vec3(tx, ty, tz);
    return pose;
}

struct SceneTimes {
    double place_s = 0, hulls_s = 0, settle_s = 0;
    SettleResult result;
    std::vector<RigidTransform> start;  // world_from_model after placement
};

Json to_rows(const RigidTransform& T, double scale) {
    Json rows = Json::array();
    for (int r = 0; r < 3; ++r) rows.push_back({T.R(r, 0), T.R(r, 1), T.R(r, 2), T.t(r) * scale});
    rows.push_back({0.0, 0.0, 0.0, 1.0});
    return rows;
}

// The scene as blender_physics.py reads it: metres, each hull about its centre of mass, which
// is where Blender (and ov9d's Bullet body) rotates a body.
void write_blender_scene(const SceneMeshes& s, const SceneTimes& t, const std::string& path) {
    const PhysicsSettings settings;
    const Room room;
    Json bodies = Json::array();
    for (size_t i = 0; i < s.bodies.size(); ++i) {
        std::string why_not;
        const auto hull = collision_hull(*s.bodies[i].mesh, settings.margin_mm, &why_not);
        if (!hull) continue;  // settle() skips it too
        Json vertices = Json::array();
        for (const Vec3& v : hull->vertices_mm) {
            const Vec3 m = (v - hull->centre_of_mass_mm) * 1e-3;
            vertices.push_back({m.x(), m.y(), m.z()});
        }
        RigidTransform world_from_com = t.start[i];
        world_from_com.t = t.start[i] * hull->centre_of_mass_mm;
        bodies.push_back({{"name", s.bodies[i].name},
                          {"hull_vertices_m", vertices},
                          {"world_from_com", to_rows(world_from_com, 1e-3)}});
    }
    const Json scene = {{"simulate_s", t.result.simulated_s},
                        {"room",
                         {{"floor_half_extent_m", room.floor_half_extent_mm * 1e-3},
                          {"wall_height_m", room.wall_height_mm * 1e-3},
                          {"wall_thickness_m", 0.2}}},
                        {"settings",
                         {{"margin_m", settings.margin_mm * 1e-3},
                          {"friction", settings.friction},
                          {"linear_damping", settings.linear_damping},
                          {"angular_damping", settings.angular_damping},
                          {"substeps", settings.substeps},
                          {"frame_s", settings.frame_s},
                          {"solver_iterations", settings.solver_iterations},
                          {"mass_kg", 1.0}}},
                        {"bodies", bodies}};
    std::ofstream(path) << scene.dump();
}

struct BlenderTimes {
    double bake_s = -1, setup_s = -1, max_speed_mm_s = -1, max_angular_rad_s = -1;
};

BlenderTimes run_blender(const Options& opt, const std::string& scene_path) {
    std::string output;
    const int status =
        run_command(shell_quote(opt.blender) + " -b --factory-startup --python " +
                        shell_quote(opt.blender_script) + " -- " + shell_quote(scene_path),
                    &output);
    const std::string line = tagged_line(output, status, "BLENDER_PHYSICS");
    return {field(line, "bake_s"), field(line, "setup_s"), field(line, "max_speed_mm_s"),
            field(line, "max_angular_rad_s")};
}

SceneTimes run_scene(SceneMeshes& s, std::uint64_t seed) {
    SceneTimes t;
    auto start = Clock::now();
    const std::vector<RigidTransform> poses = place_without_overlap(
        s.bodies, Room{}, [&](int b, int a) { return sample_drop_pose(seed, b, a); }, 1000);
    t.place_s = seconds_since(start);
    t.start = poses;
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

double median(std::vector<double> v) {
    if (v.empty()) return -1;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

int run(const Options& opt) {
    SceneMeshes meshes = load_meshes(opt.objects);
    const bool blender = !opt.no_blender && blender_available(opt.blender);
    if (blender) std::filesystem::create_directories(opt.work_dir);
    Table table({"seed", "place s", "hulls s", "settle s", "simulated s",
                 "settle s per simulated s", "at rest", "in room", "exploded", "Blender bake s",
                 "Blender / ov9d settle", "Blender's last-second speed mm/s"});
    std::vector<double> settle_s, place_s, simulated_s, per_simulated_s, bake_s, ratio;
    OthersLoad others;
    for (int k = 0; k < opt.scenes; ++k) {
        const int seed = opt.first_seed + k;
        const SceneTimes t = run_scene(meshes, seed);
        const int in_room = int(std::count(t.result.in_room.begin(), t.result.in_room.end(), true));
        BlenderTimes b;
        if (blender) {
            const std::string path = opt.work_dir + "/scene_" + std::to_string(seed) + ".json";
            write_blender_scene(meshes, t, path);
            b = run_blender(opt, path);
            bake_s.push_back(b.bake_s);
            ratio.push_back(b.bake_s / t.settle_s);
        }
        table.add({std::to_string(seed), fmt(t.place_s), fmt(t.hulls_s), fmt(t.settle_s),
                   fmt(t.result.simulated_s), fmt(t.settle_s / t.result.simulated_s),
                   t.result.at_rest ? "yes" : "no", std::to_string(in_room),
                   t.result.exploded ? "yes" : "no", blender ? fmt(b.bake_s) : "-",
                   blender ? fmt(b.bake_s / t.settle_s, 2) : "-",
                   blender ? fmt(b.max_speed_mm_s, 2) : "-"});
        settle_s.push_back(t.settle_s);
        place_s.push_back(t.place_s);
        simulated_s.push_back(t.result.simulated_s);
        per_simulated_s.push_back(t.settle_s / t.result.simulated_s);
    }
    table.print();
    std::printf(
        "\n%d scenes of %d objects: physics (place + settle) %.3f s per scene (median), settle "
        "%.3f s (max %.3f), place %.3f s, %.1f s simulated, %.3f s per simulated s; others used "
        "%.0f%% of the CPUs\n",
        opt.scenes, opt.objects, median(place_s) + median(settle_s), median(settle_s),
        *std::max_element(settle_s.begin(), settle_s.end()), median(place_s), median(simulated_s),
        median(per_simulated_s), others.percent());
    if (blender)
        std::printf(
            "Blender 3.4 rigid-body world, the same hulls, poses, room and settings, baked for "
            "the seconds ov9d simulated: %.3f s per scene (median), %.2f× ov9d's settle "
            "(median of the per-scene ratios). Differs: Blender never lets bodies sleep (ov9d "
            "does below its rest speeds), its floor is a 40 m slab (ov9d's an infinite plane), "
            "and its bake includes Blender's scene evaluation per frame.\n",
            median(bake_s), median(ratio));
    else
        std::printf("Blender not run (%s)\n", opt.no_blender ? "--no-blender" : "not found");
    print_bench_line("physics", {{"objects", std::to_string(opt.objects)},
                                 {"scenes", std::to_string(opt.scenes)},
                                 {"settle_s", fmt(median(settle_s))},
                                 {"place_s", fmt(median(place_s))},
                                 {"simulated_s", fmt(median(simulated_s))},
                                 {"settle_per_simulated_s", fmt(median(per_simulated_s))},
                                 {"blender_bake_s", fmt(median(bake_s))},
                                 {"blender_over_ov9d", fmt(median(ratio))},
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
    app.add_option("--blender", opt.blender, "Blender executable")->capture_default_str();
    app.add_option("--blender-script", opt.blender_script, "blender_physics.py")
        ->capture_default_str();
    app.add_option("--work-dir", opt.work_dir, "where the scenes for Blender go")
        ->capture_default_str();
    app.add_flag("--no-blender", opt.no_blender, "ov9d alone");
    CLI11_PARSE(app, argc, argv);
    return ov9d::bench::run(opt);
}
