// What the annotation server refuses before routing, as pure checks on a request's parts, so the
// rules are tested without a socket: a path that climbs (`..`, also percent-encoded, or a
// backslash or NUL), a request from another Origin (another site's page driving the reviewer's
// browser), a Host that is not the server (DNS rebinding), a write that is not JSON.
#pragma once

#include <string>

namespace ov9d::annotate {

// "" if the request may pass, else why not; `status` gets the HTTP status to answer with.
std::string refuse_target(const std::string& raw_target, int* status);
// `origin` is the request's Origin header ("" when absent: same-origin GETs and tools send
// none); it must be the page's own, http://<the Host the request was sent to>.
std::string refuse_origin(const std::string& origin, const std::string& host, int* status);
// `host` is the Host header; `port` the server's. Loopback names and the bound address pass;
// bound to a wildcard address (0.0.0.0, ::), any name does (the Origin check still holds).
std::string refuse_host(const std::string& host, const std::string& bound_host, int port,
                        int* status);

// "127.0.0.1:8080", "[::1]:8080": an address and port as URLs and Host headers write them.
std::string host_port(const std::string& host, int port);
std::string refuse_content_type(const std::string& method, const std::string& content_type,
                                int* status);

}  // namespace ov9d::annotate
