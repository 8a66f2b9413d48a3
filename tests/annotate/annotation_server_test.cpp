// The review server over loopback: the API's answers against the files on disk, versioned saves
// (a stale one is 409 and changes nothing), and every request it must refuse, each with the
// status that says why.
#include "annotation_server.h"

#include <gtest/gtest.h>
#include <httplib.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "common/temp_dir.h"
#include "ov9d/io/atomic_file.h"
#include "ov9d/symmetry/annotation_file.h"

namespace ov9d::annotate {
namespace {

using test::TempDir;

const std::string kMeshes = std::string(OV9D_TEST_DATA) + "/meshes";

// A set of two meshes with a proposal each, and the server on a free loopback port.
class ServerTest : public ::testing::Test {
  protected:
    void SetUp() override {
        ObjectSet set;
        set.objects.push_back(
            {"cylinder_001", "cylinder", "cylinder.stl", kMeshes + "/cylinder.stl", {}, ""});
        set.objects.push_back(
            {"teapot_001", "teapot", "teapot.stl", kMeshes + "/teapot.stl", {}, ""});
        SymmetryAnnotation cylinder;
        cylinder.name = "cylinder_001";
        cylinder.symmetries_continuous.push_back({Vec3::UnitZ(), Vec3::Zero()});
        cylinder.symmetries_discrete.push_back({axis_angle(Vec3::UnitX(), M_PI), Vec3::Zero()});
        cylinder.status = AnnotationStatus::Proposed;
        write_symmetry_annotation(path("cylinder_001"), cylinder);
        SymmetryAnnotation teapot;
        teapot.name = "teapot_001";
        teapot.status = AnnotationStatus::Proposed;
        write_symmetry_annotation(path("teapot_001"), teapot);

        ServerConfig config;
        config.port = 0;
        config.set = set;
        config.annotations_dir = dir_.path();
        config.previews = {48, 2, 2, 30, 2.0};
        server_ = std::make_unique<AnnotationServer>(config);
        port_ = server_->bind();
        thread_ = std::thread([this] { server_->serve(); });
        client_ = std::make_unique<httplib::Client>("127.0.0.1", port_);
    }
    void TearDown() override {
        server_->stop();
        thread_.join();
    }
    std::string path(const std::string& name) const { return dir_ / (name + ".json"); }
    std::string file(const std::string& name) const { return read_file(path(name)); }
    httplib::Result put(const std::string& target, const std::string& body,
                        httplib::Headers headers = {{"If-Match", "\"0\""}},
                        const std::string& type = "application/json") {
        return client_->Put(target.c_str(), headers, body, type.c_str());
    }
    static Json json_of(const httplib::Result& r) { return Json::parse(r->body); }

    TempDir dir_;
    std::unique_ptr<AnnotationServer> server_;
    std::thread thread_;
    int port_ = 0;
    std::unique_ptr<httplib::Client> client_;
};

TEST_F(ServerTest, BindsLoopbackByDefault) {
    EXPECT_EQ(ServerConfig{}.host, "127.0.0.1");
    EXPECT_EQ(server_->origin(), "http://127.0.0.1:" + std::to_string(port_));
}

TEST_F(ServerTest, ListsObjectsWithCountsAndFilters) {
    auto r = client_->Get("/api/objects");
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 200);
    const Json all = json_of(r);
    EXPECT_EQ(all["total"], 2);
    EXPECT_EQ(all["counts"]["proposed"], 2);
    EXPECT_EQ(all["objects"][0]["name"], "cylinder_001");
    EXPECT_EQ(all["objects"][0]["class"], "continuous");
    EXPECT_EQ(all["objects"][1]["class"], "none");
    const Json teapots = json_of(client_->Get("/api/objects?category=teapot"));
    ASSERT_EQ(teapots["objects"].size(), 1u);
    EXPECT_EQ(teapots["objects"][0]["name"], "teapot_001");
    EXPECT_EQ(json_of(client_->Get("/api/objects?status=accepted"))["objects"].size(), 0u);
    EXPECT_EQ(client_->Get("/api/objects?status=done")->status, 400);
}

TEST_F(ServerTest, ServesAnObjectWithItsRevisionAsETag) {
    auto r = client_->Get("/api/objects/cylinder_001");
    ASSERT_EQ(r->status, 200);
    EXPECT_EQ(r->get_header_value("ETag"), "\"0\"");
    const Json j = json_of(r);
    EXPECT_EQ(j["annotation"], to_json(read_symmetry_annotation(path("cylinder_001"))));
    EXPECT_EQ(j["next"], "teapot_001");
    EXPECT_EQ(j["prev"], "teapot_001");
    ASSERT_EQ(j["checks"].size(), 2u);  // the continuous axis, the flip
    EXPECT_EQ(client_->Get("/api/objects/bunny_001")->status, 404);
}

TEST_F(ServerTest, AcceptSavesAndAStaleSaveIsRefused) {
    auto r = put("/api/objects/cylinder_001", R"({"action": "accept", "by": "ana"})");
    ASSERT_EQ(r->status, 200) << r->body;
    EXPECT_EQ(r->get_header_value("ETag"), "\"1\"");
    const SymmetryAnnotation saved = read_symmetry_annotation(path("cylinder_001"));
    EXPECT_EQ(saved.status, AnnotationStatus::Accepted);
    EXPECT_EQ(saved.status_by, "ana");
    EXPECT_EQ(saved.revision, 1);
    EXPECT_EQ(saved.symmetries_continuous.size(), 1u);
    // Another page that loaded revision 0 saves: refused, and the file keeps ana's review.
    const std::string before = file("cylinder_001");
    auto stale = put("/api/objects/cylinder_001", R"({"action": "reject", "by": "bo"})");
    EXPECT_EQ(stale->status, 409);
    EXPECT_NE(json_of(stale)["error"].get<std::string>().find("now revision 1, accepted by ana"),
              std::string::npos);
    EXPECT_EQ(file("cylinder_001"), before);
}

TEST_F(ServerTest, AnEditSetsTheSymmetriesFromAxes) {
    auto r = put(
        "/api/objects/teapot_001",
        R"({"action": "edit", "by": "ana", "edit": {"axes": [{"axis": [0, 0, 1], "order": 4}], "approximate": true}})");
    ASSERT_EQ(r->status, 200) << r->body;
    const SymmetryAnnotation saved = read_symmetry_annotation(path("teapot_001"));
    EXPECT_EQ(saved.status, AnnotationStatus::Edited);
    EXPECT_TRUE(saved.approximate);
    ASSERT_EQ(saved.symmetries_discrete.size(), 3u);  // 90°, 180°, 270° about z
    EXPECT_NEAR(rotation_angle(saved.symmetries_discrete[0].R), M_PI / 2, 1e-9);
}

TEST_F(ServerTest, TwoSimultaneousSavesOfOneRevisionSaveOnce) {
    std::atomic<int> ok{0}, conflict{0};
    auto save = [&](const std::string& who) {
        httplib::Client c("127.0.0.1", port_);
        auto r = c.Put("/api/objects/cylinder_001", {{"If-Match", "\"0\""}},
                       R"({"action": "accept", "by": ")" + who + R"("})", "application/json");
        if (r && r->status == 200) ++ok;
        if (r && r->status == 409) ++conflict;
    };
    std::thread a(save, "ana"), b(save, "bo");
    a.join();
    b.join();
    EXPECT_EQ(ok, 1);
    EXPECT_EQ(conflict, 1);
    EXPECT_EQ(read_symmetry_annotation(path("cylinder_001")).revision, 1);
}

TEST_F(ServerTest, RefusesSavesThatAreNotReviews) {
    const std::string before = file("cylinder_001");
    auto no_version = put("/api/objects/cylinder_001", R"({"action": "accept"})", {});
    EXPECT_EQ(no_version->status, 428);
    auto broken = put("/api/objects/cylinder_001", R"({"action": "accept")");
    EXPECT_EQ(broken->status, 400);
    auto unknown = put("/api/objects/cylinder_001", R"({"action": "accept", "score": 1})");
    EXPECT_EQ(unknown->status, 400);
    EXPECT_NE(unknown->body.find("score"), std::string::npos) << unknown->body;
    auto bad_action = put("/api/objects/cylinder_001", R"({"action": "delete"})");
    EXPECT_EQ(bad_action->status, 400);
    auto bad_order =
        put("/api/objects/cylinder_001",
            R"({"action": "edit", "edit": {"axes": [{"axis": [0, 0, 1], "order": 13}]}})");
    EXPECT_EQ(bad_order->status, 400);
    auto not_json = put("/api/objects/cylinder_001", "action=accept", {{"If-Match", "\"0\""}},
                        "application/x-www-form-urlencoded");
    EXPECT_EQ(not_json->status, 415);
    auto huge = put("/api/objects/cylinder_001",
                    R"({"action": "accept", "note": ")" + std::string(100 * 1024, 'x') + R"("})");
    EXPECT_EQ(huge->status, 413);
    auto unknown_object = put("/api/objects/bunny_001", R"({"action": "accept"})");
    EXPECT_EQ(unknown_object->status, 404);
    EXPECT_EQ(file("cylinder_001"), before);
}

TEST_F(ServerTest, RefusesTraversalOtherOriginsHostsAndMethods) {
    for (const char* target :
         {"/static/../annotation_server.h", "/static/%2e%2e/x", "/static/%2E%2e%2fetc%2fpasswd",
          "/api/objects/..%2fcylinder_001", "/static/..%5cx", "/api/objects/cylinder_001%00"}) {
        SCOPED_TRACE(target);
        auto r = client_->Get(target);
        ASSERT_TRUE(r);
        EXPECT_EQ(r->status, 400);
    }
    EXPECT_EQ(client_->Get("/static/annotation_server.cpp")->status, 404);
    EXPECT_EQ(client_->Get("/object/bunny_001")->status, 404);
    EXPECT_EQ(client_->Get("/api/objects", {{"Origin", "http://evil.example"}})->status, 403);
    EXPECT_EQ(client_->Get("/api/objects", {{"Origin", server_->origin()}})->status, 200);
    auto foreign_save = put("/api/objects/cylinder_001", R"({"action": "accept"})",
                            {{"If-Match", "\"0\""}, {"Origin", "http://evil.example"}});
    EXPECT_EQ(foreign_save->status, 403);
    EXPECT_EQ(read_symmetry_annotation(path("cylinder_001")).revision, 0);
    EXPECT_EQ(client_->Get("/api/objects", {{"Host", "evil.example"}})->status, 421);
    // Decoded as httplib decodes them, %u escapes climb too.
    EXPECT_EQ(client_->Get("/static/%u002e%u002e/x")->status, 400);
    EXPECT_EQ(client_->Delete("/api/objects/cylinder_001")->status, 405);
}

TEST_F(ServerTest, SavesFromThePageAsServedUnderLocalhost) {
    const std::string localhost = "localhost:" + std::to_string(port_);
    auto r = put("/api/objects/cylinder_001", R"({"action": "accept"})",
                 {{"If-Match", "\"0\""}, {"Host", localhost}, {"Origin", "http://" + localhost}});
    EXPECT_EQ(r->status, 200) << r->body;
    // The page of another port, or the 127.0.0.1 page saving to localhost, is another origin.
    auto other = put("/api/objects/cylinder_001", R"({"action": "reject"})",
                     {{"If-Match", "\"1\""},
                      {"Host", localhost},
                      {"Origin", "http://127.0.0.1:" + std::to_string(port_)}});
    EXPECT_EQ(other->status, 403);
}

TEST_F(ServerTest, BytesThatAreNotUtf8AreAnswerNotACrash) {
    // A hand-written file whose note is Latin-1 ("café").
    write_file_atomic(path("teapot_001"),
                      std::string("{\"name\": \"teapot_001\", \"note\": \"caf\xe9\"}"));
    auto one = client_->Get("/api/objects/teapot_001");
    ASSERT_TRUE(one);
    EXPECT_EQ(one->status, 500);  // the file does not parse: said, in valid JSON
    EXPECT_NO_THROW(Json::parse(one->body));
    auto index = client_->Get("/api/objects");
    ASSERT_TRUE(index);
    EXPECT_EQ(index->status, 200);
    EXPECT_EQ(Json::parse(index->body)["counts"]["unreadable"], 1);
    auto name = client_->Get("/api/objects/%FF");
    ASSERT_TRUE(name);
    EXPECT_EQ(name->status, 404);
    EXPECT_NO_THROW(Json::parse(name->body));
    auto body = put("/api/objects/cylinder_001", "{\"action\": \"accept\", \"by\": \"\xff\"}");
    ASSERT_TRUE(body);
    EXPECT_EQ(body->status, 400);
    // Still serving.
    EXPECT_EQ(client_->Get("/api/objects")->status, 200);
}

TEST_F(ServerTest, ServesItsPagesAndRenders) {
    auto index = client_->Get("/");
    ASSERT_EQ(index->status, 200);
    EXPECT_NE(index->body.find("ov9d symmetry review"), std::string::npos);
    EXPECT_EQ(index->get_header_value("Content-Type"), "text/html; charset=utf-8");
    EXPECT_EQ(client_->Get("/object/cylinder_001")->status, 200);
    EXPECT_EQ(client_->Get("/static/object.js")->get_header_value("Content-Type"),
              "text/javascript; charset=utf-8");
    auto views = client_->Get("/api/objects/cylinder_001/views.png");
    ASSERT_EQ(views->status, 200);
    EXPECT_EQ(views->get_header_value("Content-Type"), "image/png");
    EXPECT_EQ(views->body.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    EXPECT_EQ(client_->Get("/api/objects/cylinder_001/checks/1/difference.png")->status, 200);
    EXPECT_EQ(client_->Get("/api/objects/cylinder_001/checks/2/rotated.png")->status, 404);
}

// More objects than the server keeps loaded (16): every picture still renders (ASan would see
// a model freed under a request).
TEST(ServerModelCache, ManyObjectsInTurn) {
    TempDir dir;
    ObjectSet set;
    for (int i = 0; i < 18; ++i) {
        const std::string name = "cylinder_" + std::to_string(100 + i);
        set.objects.push_back(
            {name, "cylinder", "cylinder.stl", kMeshes + "/cylinder.stl", {}, ""});
        SymmetryAnnotation a;
        a.name = name;
        a.status = AnnotationStatus::Proposed;
        write_symmetry_annotation(dir / (name + ".json"), a);
    }
    ServerConfig config;
    config.port = 0;
    config.set = set;
    config.annotations_dir = dir.path();
    config.previews = {24, 1, 1, 30, 2.0};
    AnnotationServer server(config);
    const int port = server.bind();
    std::thread serving([&] { server.serve(); });
    httplib::Client client("127.0.0.1", port);
    for (const ObjectEntry& o : set.objects) {
        auto r = client.Get(("/api/objects/" + o.name + "/views.png").c_str());
        ASSERT_TRUE(r) << o.name;
        EXPECT_EQ(r->status, 200) << o.name;
    }
    server.stop();
    serving.join();
}

}  // namespace
}  // namespace ov9d::annotate
