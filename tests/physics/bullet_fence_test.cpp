// The physics stage keeps Bullet to itself: none of its headers includes one of Bullet's (the
// .cpp files do), so no other stage compiles against Bullet.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace ov9d {
namespace {

TEST(PhysicsFence, NoHeaderOfThePhysicsStageIncludesBullet) {
    int headers = 0;
    for (const auto& entry :
         std::filesystem::directory_iterator(std::string(OV9D_SOURCE_DIR) + "/src/ov9d/physics")) {
        if (entry.path().extension() != ".h") continue;
        ++headers;
        std::ifstream in(entry.path());
        std::string line;
        while (std::getline(in, line)) {
            if (line.rfind("#include", 0) != 0) continue;
            for (const char* bullet : {"<bt", "\"bt", "LinearMath/", "BulletCollision/",
                                       "BulletDynamics/", "HACD/", "bullet/"})
                EXPECT_EQ(line.find(bullet), std::string::npos) << entry.path() << ": " << line;
        }
    }
    EXPECT_GE(headers, 4);
}

}  // namespace
}  // namespace ov9d
