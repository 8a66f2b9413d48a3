// What the annotation server refuses before routing, as pure checks on a request's parts, so the
// rules are tested without a socket: a path that climbs (`..`, also percent-encoded, or a
// backslash or NUL), a request from another Origin (another site's page driving the reviewer's
// browser), a Host that is not the server (DNS rebinding), a write that is not JSON.
#pragma once

#include <string>

namespace ov9d::annotate {

// "" if the request may pass, else why not; `status` gets the HTTP status to answer with.
std::string refuse_target(const std::string& raw_target, int* status);
// `origin` is the request's Origin header ("" when absent: same-origin GETs and tools send none).
std::string refuse_origin(const std::string& origin, const std::string& served_origin, int* status);
// `host` is the Host header; `port` the server's.
std::string refuse_host(const std::string& host, const std::string& bound_host, int port,
                        int* status);
std::string refuse_content_type(const std::string& method, const std::string& content_type,
                                int* status);

// An object name as sets name them: letters, digits, '_', '-', '.', not starting with '.'.
bool is_object_name(const std::string& name);

}  // namespace ov9d::annotate
