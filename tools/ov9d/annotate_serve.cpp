// `ov9d annotate serve`: the review web UI on a local port until Ctrl-C.
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "annotation_server.h"
#include "commands.h"
#include "ov9d/core/error.h"
#include "ov9d/mesh/object_set.h"

namespace ov9d::cli {
namespace {

struct ServeCommandOptions {
    std::string set, annotations, host = "127.0.0.1", unit;
    int port = 8080;
};

int serve_command(const ServeCommandOptions& opt) {
    annotate::ServerConfig config;
    config.set = open_set_option(opt.set, opt.unit);
    const size_t objects = config.set.objects.size();
    config.annotations_dir = opt.annotations;
    config.host = opt.host;
    config.port = opt.port;
    if (opt.port < 0 || opt.port > 65535) throw Error("--port", "must be 0 to 65535");
    // SIGINT and SIGTERM are waited for here, not handled: stopping the server from a signal
    // handler would not be safe.
    sigset_t signals;
    sigemptyset(&signals);
    sigaddset(&signals, SIGINT);
    sigaddset(&signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &signals, nullptr);
    annotate::AnnotationServer server(std::move(config));
    server.bind();
    std::fprintf(stderr, "annotate serve: %zu objects, annotations in %s\n", objects,
                 opt.annotations.c_str());
    std::printf("serving %s/ (Ctrl-C stops)\n", server.origin().c_str());
    std::fflush(stdout);
    std::thread waiter([&server, signals] {
        int signal = 0;
        sigwait(&signals, &signal);
        server.stop();
    });
    server.serve();
    // serve() also ends when the socket fails; wake the waiter so it can be joined.
    pthread_kill(waiter.native_handle(), SIGTERM);
    waiter.join();
    return 0;
}

}  // namespace

void add_annotate_serve_command(CLI::App* annotate, Action* action) {
    auto opt = std::make_shared<ServeCommandOptions>();
    CLI::App* serve = annotate->add_subcommand(
        "serve",
        "Serve the review web UI: an index of the objects by status and category, and a page per "
        "object with ov9d's renders of it, its axes drawn, each symmetry beside its rotated copy "
        "and their difference; accept (a), reject (r), edit (e), next (n) and previous (p).");
    serve->footer(
        "\nBinds 127.0.0.1 unless --host says otherwise; serves only its own pages and the set's "
        "objects by name. Saves are atomic; a save from a page that loaded an older revision is "
        "refused (409) and the page says so.\n\n"
        "Examples:\n"
        "  ov9d annotate propose examples/objects --out /tmp/annotations\n"
        "  ov9d annotate serve examples/objects --annotations /tmp/annotations --port 8080\n"
        "  (then open http://127.0.0.1:8080/)");
    serve->add_option("set", opt->set, "object set: objectset.json, its folder, or a tree")
        ->required();
    serve->add_option("--annotations", opt->annotations, "annotations folder")->required();
    serve->add_option("--port", opt->port, "port (0: any free one)")->capture_default_str();
    serve->add_option("--host", opt->host, "address to bind")->capture_default_str();
    serve->add_option("--unit", opt->unit, "unit of a discovered tree's meshes: mm, cm or m");
    serve->callback([opt, action] { *action = [opt] { return serve_command(*opt); }; });
}

}  // namespace ov9d::cli
