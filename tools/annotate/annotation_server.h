// `ov9d annotate serve`: the review web UI's server. Serves the pages (built into the binary),
// the object list with each one's status, one object's annotation, ov9d's own renders of it
// with the proposed axes drawn and beside each symmetry's rotated copy, and saves reviews.
// cpp-httplib is seen by annotation_server.cpp only.
//
// Only what it must: the pages, and objects of the set by name (never a path from the URL);
// saves are atomic and versioned (a stale save gets 409), bodies are small JSON reviews, and
// requests from another Origin or Host are refused. It binds 127.0.0.1 unless told otherwise.
#pragma once

#include <memory>
#include <string>

#include "ov9d/generate/symmetry_preview.h"
#include "ov9d/mesh/object_set.h"

namespace ov9d::annotate {

struct ServerConfig {
    std::string host = "127.0.0.1";
    int port = 8080;  // 0: any free port (tests)
    ObjectSet set;
    std::string annotations_dir;
    PreviewSettings previews{224, 8, 4, 30, 1.8};
    size_t max_body_bytes = 64 * 1024;
};

class AnnotationServer {
  public:
    explicit AnnotationServer(ServerConfig config);
    ~AnnotationServer();
    AnnotationServer(const AnnotationServer&) = delete;
    AnnotationServer& operator=(const AnnotationServer&) = delete;

    // Binds the socket; returns the port. Throws ov9d::Error when it cannot.
    int bind();
    // Serves until stop() (from another thread or a signal handler's thread).
    void serve();
    void stop();
    // "http://127.0.0.1:8080": what pages are served as, and the only Origin accepted.
    std::string origin() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace ov9d::annotate
