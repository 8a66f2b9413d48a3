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
    if (t.size() > 2048) {
        *status = 414;
        return "the request target is too long";
    }
    return "";
}

std::string refuse_origin(const std::string& origin, const std::string& served_origin,
                          int* status) {
    *status = 403;
    if (origin.empty() || origin == served_origin) return "";
    return "requests from origin " + origin + " are refused (this server is " + served_origin + ")";
}

std::string refuse_host(const std::string& host, const std::string& bound_host, int port,
                        int* status) {
    *status = 421;
    const std::string p = ":" + std::to_string(port);
    const std::string h = lower(host);
    if (h == lower(bound_host) + p || h == "localhost" + p || h == "127.0.0.1" + p ||
        h == "[::1]" + p)
        return "";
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

bool is_object_name(const std::string& name) {
    if (name.empty() || name.size() > 200 || name[0] == '.') return false;
    return std::all_of(name.begin(), name.end(), [](unsigned char c) {
        return std::isalnum(c) || c == '_' || c == '-' || c == '.';
    });
}

}  // namespace ov9d::annotate
