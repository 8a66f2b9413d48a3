#include "request_guard.h"

#include <algorithm>
#include <cctype>

namespace ov9d::annotate {
namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

}  // namespace

std::string refuse_target(const std::string& raw_target, int* status) {
    *status = 400;
    const std::string t = lower(raw_target);
    if (t.empty() || t[0] != '/') return "the request target is not an absolute path";
    if (t.find("..") != std::string::npos || t.find("%2e%2e") != std::string::npos ||
        t.find(".%2e") != std::string::npos || t.find("%2e.") != std::string::npos)
        return "the path climbs out ('..')";
    if (t.find('\\') != std::string::npos || t.find("%5c") != std::string::npos)
        return "the path holds a backslash";
    if (t.find("%00") != std::string::npos || t.find('\0') != std::string::npos)
        return "the path holds a NUL";
    if (t.find("%2f") != std::string::npos) return "the path holds an encoded '/'";
    if (t.find("%u") != std::string::npos) return "the path holds a %u escape";
    if (t.size() > 2048) {
        *status = 414;
        return "the request target is too long";
    }
    return "";
}

std::string host_port(const std::string& host, int port) {
    const bool ipv6 = host.find(':') != std::string::npos && host.front() != '[';
    return (ipv6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
}

std::string refuse_origin(const std::string& origin, const std::string& host, int* status) {
    *status = 403;
    const std::string served = "http://" + lower(host);
    if (origin.empty() || lower(origin) == served) return "";
    return "requests from origin " + origin + " are refused (this page is " + served + ")";
}

std::string refuse_host(const std::string& host, const std::string& bound_host, int port,
                        int* status) {
    *status = 421;
    const std::string h = lower(host);
    if (bound_host == "0.0.0.0" || bound_host == "::") {
        if (!h.empty()) return "";
    } else if (h == lower(host_port(bound_host, port)) || h == host_port("localhost", port) ||
               h == host_port("127.0.0.1", port) || h == host_port("::1", port)) {
        return "";
    }
    return "Host '" + host + "' is not this server";
}

std::string refuse_content_type(const std::string& method, const std::string& content_type,
                                int* status) {
    *status = 415;
    if (method != "PUT" && method != "POST") return "";
    const std::string type = lower(content_type.substr(0, content_type.find(';')));
    if (type == "application/json") return "";
    return "a save must be application/json, not '" + content_type + "'";
}

}  // namespace ov9d::annotate
