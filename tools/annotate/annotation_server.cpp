#include "annotation_server.h"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include <httplib.h>

#include "object_catalog.h"
#include "ov9d/core/error.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/mesh/load_mesh.h"
#include "ov9d/render/embree_device.h"
#include "ov9d/symmetry/annotation_lock.h"
#include "ov9d/symmetry/annotation_review.h"
#include "ov9d/symmetry/propose_set.h"
#include "pages.h"
#include "request_guard.h"
#include "symmetry_checks.h"

namespace ov9d::annotate {
namespace {

// Text from files and requests may be any bytes: invalid UTF-8 becomes U+FFFD rather than an
// exception (which, thrown while answering, would end the server).
std::string dump(const Json& json) {
    return json.dump(-1, ' ', false, Json::error_handler_t::replace) + "\n";
}

void send_error(httplib::Response& res, int status, const std::string& why) {
    res.status = status;
    res.set_content(dump(Json{{"error", why}}), "application/json");
}

void send_json(httplib::Response& res, const Json& json) {
    res.status = 200;
    res.set_content(dump(json), "application/json");
}

bool send_page(httplib::Response& res, const std::string& name) {
    const Page* page = find_page(name);
    if (!page) return false;
    res.set_content(page->body, page->content_type);
    res.set_header("Cache-Control", "no-cache");
    return true;
}

std::string status_text(int status) {
    switch (status) {
        case 400:
            return "bad request";
        case 404:
            return "not found";
        case 405:
            return "method not allowed";
        case 413:
            return "the body is too large";
        case 414:
            return "the request target is too long";
        case 431:
            return "the request headers are too large";
    }
    return "error " + std::to_string(status);
}

void symmetries_to_json_of(const SymmetryAnnotation& a, Json* out) {
    ObjectInfo info;
    apply_symmetry_annotation(a, &info);
    symmetries_to_json(info, out);
}

std::string etag(int revision) {
    return "\"" + std::to_string(revision) + "\"";
}

// The revision an If-Match header names ("3" or "\"3\""), or -1 if it is not one.
int if_match_revision(const std::string& header) {
    std::string v = header;
    if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
    if (v.empty() || v.size() > 9 || v.find_first_not_of("0123456789") != std::string::npos)
        return -1;
    return std::stoi(v);
}

}  // namespace

struct AnnotationServer::Impl {
    ServerConfig config;
    httplib::Server http;
    int port = 0;
    std::atomic<bool> serving{false}, served{false}, stop_requested{false};
    std::map<std::string, size_t> index_of;  // name → position in the set
    EmbreeDevice device;
    std::mutex save_mutex;  // one save at a time: read revision, compare, write
    std::mutex model_mutex, png_mutex;
    std::map<std::string, std::shared_ptr<const Model>> models;
    std::map<std::string, std::string> pngs;  // "<name>|<revision>|<picture>" → PNG bytes

    std::string path_of(const std::string& name) const {
        return (std::filesystem::path(config.annotations_dir) / (name + ".json")).string();
    }
    const ObjectEntry* object(const std::string& name) const {
        const auto it = index_of.find(name);
        return it == index_of.end() ? nullptr : &config.set.objects[it->second];
    }
    // Loaded outside the lock (a large scan takes seconds; other pictures need not wait).
    std::shared_ptr<const Model> model(const ObjectEntry& entry) {
        {
            std::lock_guard<std::mutex> lock(model_mutex);
            if (auto it = models.find(entry.name); it != models.end()) return it->second;
        }
        auto loaded =
            std::make_shared<const Model>(load_model(entry.mesh_path, entry.unit_request()));
        std::lock_guard<std::mutex> lock(model_mutex);
        if (models.size() >= 16) models.clear();  // a reviewer moves on: keep memory bounded
        return models.emplace(entry.name, std::move(loaded)).first->second;
    }
    std::string origin() const { return "http://" + host_port(config.host, port); }

    void install_guards();
    void install_pages();
    void install_api();
    void get_object(const httplib::Request& req, httplib::Response& res);
    void put_object(const httplib::Request& req, httplib::Response& res);
    void get_picture(const httplib::Request& req, httplib::Response& res);
};

void AnnotationServer::Impl::install_guards() {
    http.set_payload_max_length(config.max_body_bytes);
    // Debian's cpp-httplib serves with 8 threads, and an idle keep-alive connection holds one:
    // two reviewers' browsers (6 connections each) would stall every request for seconds.
    http.new_task_queue = [] { return new httplib::ThreadPool(32); };
    http.set_keep_alive_timeout(1);
    http.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
        int status = 400;
        std::string why;
        if (req.method != "GET" && req.method != "HEAD" && req.method != "PUT") {
            status = 405;
            why = "method " + req.method + " is not served";
        }
        if (why.empty()) why = refuse_target(req.target, &status);
        if (why.empty()) why = refuse_target(req.path, &status);  // as decoded: %u escapes too
        const std::string host = req.get_header_value("Host");
        if (why.empty()) why = refuse_host(host, config.host, port, &status);
        if (why.empty()) why = refuse_origin(req.get_header_value("Origin"), host, &status);
        if (why.empty())
            why = refuse_content_type(req.method, req.get_header_value("Content-Type"), &status);
        if (why.empty()) return httplib::Server::HandlerResponse::Unhandled;
        send_error(res, status, why);
        return httplib::Server::HandlerResponse::Handled;
    });
    http.set_error_handler([](const httplib::Request&, httplib::Response& res) {
        if (res.body.empty()) send_error(res, res.status, status_text(res.status));
    });
    http.set_exception_handler(
        [](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
            // Nothing may leave this handler: httplib would terminate the process.
            try {
                try {
                    std::rethrow_exception(ep);
                } catch (const Error& e) {
                    send_error(res, 500, e.what());
                } catch (const std::exception& e) {
                    send_error(res, 500, e.what());
                }
            } catch (...) {
                res.status = 500;
                res.set_content("{\"error\": \"internal error\"}\n", "application/json");
            }
        });
}

void AnnotationServer::Impl::install_pages() {
    http.Get("/",
             [](const httplib::Request&, httplib::Response& res) { send_page(res, "index.html"); });
    http.Get(R"(/object/([^/]+))", [this](const httplib::Request& req, httplib::Response& res) {
        if (!object(req.matches[1]))
            return send_error(res, 404,
                              "no object '" + std::string(req.matches[1]) + "' in the set");
        send_page(res, "object.html");
    });
    http.Get(R"(/static/([^/]+))", [](const httplib::Request& req, httplib::Response& res) {
        if (!send_page(res, req.matches[1])) send_error(res, 404, "no such page");
    });
}

void AnnotationServer::Impl::install_api() {
    http.Get("/api/objects", [this](const httplib::Request& req, httplib::Response& res) {
        const std::string status = req.get_param_value("status");
        static const std::set<std::string> statuses = {
            "", "proposed", "accepted", "rejected", "edited", "none", "unreadable"};
        if (!statuses.count(status))
            return send_error(res, 400, "unknown status filter '" + status + "'");
        send_json(res, catalog_json(read_catalog(config.set, config.annotations_dir), status,
                                    req.get_param_value("category")));
    });
    http.Get(R"(/api/objects/([^/]+))",
             [this](const httplib::Request& req, httplib::Response& res) { get_object(req, res); });
    http.Put(R"(/api/objects/([^/]+))",
             [this](const httplib::Request& req, httplib::Response& res) { put_object(req, res); });
    http.Get(
        R"(/api/objects/([^/]+)/(views|checks/[0-9]{1,3}/rotated|checks/[0-9]{1,3}/difference)\.png)",
        [this](const httplib::Request& req, httplib::Response& res) { get_picture(req, res); });
}

void AnnotationServer::Impl::get_object(const httplib::Request& req, httplib::Response& res) {
    const std::string name = req.matches[1];
    const ObjectEntry* entry = object(name);
    if (!entry) return send_error(res, 404, "no object '" + name + "' in the set");
    std::error_code ec;
    if (!std::filesystem::exists(path_of(name), ec))
        return send_error(res, 404,
                          "no annotation for '" + name + "' yet: run `ov9d annotate propose`");
    const SymmetryAnnotation a = read_symmetry_annotation(path_of(name));
    const size_t i = index_of.at(name), n = config.set.objects.size();
    Json checks = Json::array();
    for (const SymmetryCheck& c : symmetry_checks(a)) checks.push_back(c.label);
    Json axes = Json::array();  // what an edit starts from: the current symmetries
    for (const ReviewAxis& r : review_axes_of(a))
        axes.push_back(
            {{"axis", {r.axis.x(), r.axis.y(), r.axis.z()}}, {"order", r.order}, {"flip", r.flip}});
    send_json(res, {{"annotation", to_json(a)},
                    {"category", entry->category},
                    {"mesh", entry->mesh},
                    {"position", i + 1},
                    {"total", n},
                    {"prev", config.set.objects[(i + n - 1) % n].name},
                    {"next", config.set.objects[(i + 1) % n].name},
                    {"checks", checks},
                    {"axes", axes}});
    res.set_header("ETag", etag(a.revision));
}

void AnnotationServer::Impl::put_object(const httplib::Request& req, httplib::Response& res) {
    const std::string name = req.matches[1];
    if (!object(name)) return send_error(res, 404, "no object '" + name + "' in the set");
    if (!req.has_header("If-Match"))
        return send_error(res, 428, "a save names the revision it edits (If-Match)");
    const int expected = if_match_revision(req.get_header_value("If-Match"));
    if (expected < 0) return send_error(res, 400, "If-Match is not a revision");
    Json body;
    try {
        body = parse_json(req.body, "the request body");
    } catch (const Error& e) {
        return send_error(res, 400, e.what());
    }
    // Read, compare and write under the folder's lock: another server or `annotate propose`
    // may write the same file.
    std::lock_guard<std::mutex> lock(save_mutex);
    const AnnotationFolderLock folder_lock(config.annotations_dir);
    std::error_code ec;
    if (!std::filesystem::exists(path_of(name), ec))
        return send_error(res, 404, "no annotation for '" + name + "' to review");
    const SymmetryAnnotation current = read_symmetry_annotation(path_of(name));
    if (current.revision != expected) {
        res.set_header("ETag", etag(current.revision));
        send_error(res, 409,
                   "'" + name + "' was saved since you loaded it (now revision " +
                       std::to_string(current.revision) + ", " +
                       annotation_status_name(current.status) +
                       (current.status_by.empty() ? "" : " by " + current.status_by) +
                       "); reload to see it");
        return;
    }
    SymmetryAnnotation next;
    try {
        next = apply_review(current, body, "the request body", utc_timestamp_now());
    } catch (const Error& e) {
        return send_error(res, 400, e.what());
    }
    write_symmetry_annotation(path_of(name), next);
    res.set_header("ETag", etag(next.revision));
    send_json(res, {{"annotation", to_json(next)}});
}

void AnnotationServer::Impl::get_picture(const httplib::Request& req, httplib::Response& res) {
    const std::string name = req.matches[1], picture = req.matches[2];
    const ObjectEntry* entry = object(name);
    if (!entry) return send_error(res, 404, "no object '" + name + "' in the set");
    std::error_code ec;
    if (!std::filesystem::exists(path_of(name), ec))
        return send_error(res, 404, "no annotation for '" + name + "' yet");
    const SymmetryAnnotation a = read_symmetry_annotation(path_of(name));
    // checks/<k>/rotated|difference: k is checked before anything is loaded or rendered.
    size_t check = 0;
    if (picture != "views") {
        check = std::stoul(picture.substr(7, picture.find('/', 7) - 7));  // ≤ 3 digits
        if (check >= symmetry_checks(a).size())
            return send_error(res, 404,
                              "no check " + std::to_string(check) + " for '" + name + "'");
    }
    // Keyed by what the pictures show (the symmetries), not the revision: an accept changes the
    // status, not the pictures.
    Json shown = Json::object();
    symmetries_to_json_of(a, &shown);
    const std::string key = name + "|" + dump(shown) + "|" + picture;
    {
        std::lock_guard<std::mutex> lock(png_mutex);
        if (auto it = pngs.find(key); it != pngs.end()) {
            res.set_content(it->second, "image/png");
            return;
        }
    }
    // Renders what was asked and its companion (a check's rotated views and their difference
    // come from one comparison), and caches both.
    const std::shared_ptr<const Model> m = model(*entry);
    std::vector<std::pair<std::string, std::string>> rendered;
    const std::string prefix = name + "|" + dump(shown) + "|";
    if (picture == "views") {
        std::vector<Rgb8Image> images;
        for (PreviewView& v : render_object_views(device, *m, drawn_axes(a), config.previews))
            images.push_back(std::move(v.image));
        rendered.emplace_back(prefix + picture, encode_png(side_by_side(images)));
    } else {
        const SymmetryComparison comparison = compare_symmetry(
            device, *m, symmetry_checks(a)[check].model_from_model, config.previews);
        const std::string base = prefix + "checks/" + std::to_string(check) + "/";
        rendered.emplace_back(base + "rotated", encode_png(side_by_side(comparison.rotated)));
        rendered.emplace_back(base + "difference", encode_png(side_by_side(comparison.difference)));
    }
    std::lock_guard<std::mutex> lock(png_mutex);
    if (pngs.size() > 256) pngs.clear();
    for (auto& [k, png] : rendered) {
        if (k == key) res.set_content(png, "image/png");
        pngs[k] = std::move(png);
    }
}

AnnotationServer::AnnotationServer(ServerConfig config) : impl_(std::make_unique<Impl>()) {
    impl_->config = std::move(config);
    for (size_t i = 0; i < impl_->config.set.objects.size(); ++i)
        impl_->index_of.emplace(impl_->config.set.objects[i].name, i);
    impl_->install_guards();
    impl_->install_pages();
    impl_->install_api();
}

AnnotationServer::~AnnotationServer() {
    stop();
}

int AnnotationServer::bind() {
    const ServerConfig& c = impl_->config;
    const int port = c.port == 0 ? impl_->http.bind_to_any_port(c.host)
                                 : (impl_->http.bind_to_port(c.host, c.port) ? c.port : -1);
    if (port <= 0)
        throw Error(c.host + ":" + std::to_string(c.port),
                    "cannot listen there (in use, or not an address of this machine)");
    impl_->port = port;
    return port;
}

// httplib's stop() before its loop starts is lost (the loop then runs for ever), so stop()
// waits for the loop to be running, unless serve() has not begun or has already returned.
void AnnotationServer::serve() {
    impl_->serving = true;
    if (!impl_->stop_requested) impl_->http.listen_after_bind();
    impl_->served = true;
}

void AnnotationServer::stop() {
    impl_->stop_requested = true;
    if (!impl_->serving) return;
    while (!impl_->http.is_running() && !impl_->served)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    impl_->http.stop();
}
std::string AnnotationServer::origin() const {
    return impl_->origin();
}

}  // namespace ov9d::annotate
