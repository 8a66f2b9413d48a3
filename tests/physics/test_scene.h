// The test scene: 20 of the repository's meshes at sizes household objects have, as bodies.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "mesh/mesh_test_util.h"
#include "physics_test_util.h"

namespace ov9d::test {

struct TestScene {
    std::vector<std::unique_ptr<Model>> models;  // stable addresses for the bodies' meshes
    std::vector<PhysicsBody> bodies;
    std::vector<MeasuredBody> measured;  // per body
};

// fuze (a bottle, 72 × 73 × 215 mm), Duck (165 mm), bunny (155 mm), 3 teapots (126 mm) and
// cylinders (20 × 20 × 80 mm) up to `count` bodies; poses from place_without_overlap() with
// drop_box_sampler(seed, half_xy_mm): the generator's ±300 mm, or less for a pile.
inline TestScene make_test_scene(int count, std::uint64_t seed, double half_xy_mm = 300) {
    LogCapture quiet;  // Duck.glb's declared metres overridden: a warning, expected
    TestScene scene;
    const auto add = [&](const std::string& file, double mm_per_unit, int copies) {
        scene.models.push_back(std::make_unique<Model>(load_scaled(file, mm_per_unit)));
        for (int c = 0; c < copies && int(scene.bodies.size()) < count; ++c) {
            PhysicsBody body;
            body.name = file + "#" + std::to_string(c);
            body.mesh = &scene.models.back()->mesh;
            scene.bodies.push_back(body);
            scene.measured.push_back(measured(*body.mesh, 17 + scene.bodies.size()));
        }
    };
    add("fuze.obj", 1000, 1);
    add("Duck.glb", 100, 1);
    add("bunny.ply", 1000, 1);
    add("teapot.stl", 2, 3);
    add("cylinder.stl", 10, count);
    const std::vector<RigidTransform> poses =
        place_without_overlap(scene.bodies, Room{}, drop_box_sampler(seed, half_xy_mm), 1000);
    for (std::size_t i = 0; i < poses.size(); ++i) scene.bodies[i].world_from_model = poses[i];
    return scene;
}

}  // namespace ov9d::test
