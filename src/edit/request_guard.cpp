// RequestGuard: the Host, Origin, token and body checks of every `kao edit` request.
#include "edit/request_guard.h"
#include <algorithm>
#include <cctype>
#include <sys/random.h>
#include <stdexcept>

namespace kao {

namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

// Equal strings, compared in a time that does not tell how much of `given` matched.
bool same_secret(const std::string& given, const std::string& secret) {
    unsigned char differ = given.size() == secret.size() ? 0 : 1;
    for (size_t i = 0; i < given.size(); ++i) differ |= (unsigned char)(given[i] ^ secret[i % secret.size()]);
    return differ == 0;
}

// The media type of a Content-Type value, without its parameters ("; charset=utf-8").
std::string media_type(const std::string& content_type) {
    std::string t = content_type.substr(0, content_type.find(';'));
    t.erase(std::remove_if(t.begin(), t.end(), [](unsigned char c) { return std::isspace(c); }), t.end());
    return lower(t);
}

Refusal refused(int status, std::string message, bool token = false) { return Refusal{status, std::move(message), token}; }

}  // namespace

RequestGuard::RequestGuard(int port, std::string token) : port_(port), token_(std::move(token)) {}

std::string RequestGuard::page_address() const {
    return "http://127.0.0.1:" + std::to_string(port_) + "/?token=" + token_;
}

std::optional<Refusal> RequestGuard::check(const RequestFacts& r) const {
    const std::string port = ":" + std::to_string(port_);
    const std::string host = lower(r.host.value_or(""));
    const bool own_host = host == "127.0.0.1" + port || host == "localhost" + port ||
                          (port_ == 80 && (host == "127.0.0.1" || host == "localhost"));
    if (!own_host)
        return refused(403, (r.host ? "Host \"" + *r.host + "\"" : std::string("a request without a Host")) +
                                " is not this server: kao edit answers only 127.0.0.1" + port + " and localhost" + port);
    if (r.origin) {
        const std::string origin = lower(*r.origin);
        if (origin != "http://127.0.0.1" + port && origin != "http://localhost" + port)
            return refused(403, "a request from the page at \"" + *r.origin +
                                    "\" is refused: only kao edit's own page may call it");
    }
    if (auto body = check_body(r)) return body;
    if (r.path == "/") return check_token(r.page_token, "page address");
    if (r.path.compare(0, 5, "/api/") != 0) return std::nullopt;  // the page's own files, or a 404
    if (auto token = check_token(r.token, "X-Kao-Token header")) return token;
    if (r.method == "POST" && media_type(r.content_type.value_or("")) != "application/json")
        return refused(415, "expected Content-Type: application/json, got " +
                                (r.content_type ? "\"" + *r.content_type + "\"" : std::string("none")));
    return std::nullopt;
}

// A body only with a Content-Length (a chunked or unframed body could be any size) of at most
// kMaxBodyBytes; a POST always says its length (0 for the actions).
std::optional<Refusal> RequestGuard::check_body(const RequestFacts& r) const {
    if (r.transfer_encoding) return refused(411, "a body needs a Content-Length: kao edit takes no Transfer-Encoding");
    if (!r.content_length) {
        if (r.method == "POST") return refused(411, "a POST needs a Content-Length");
        return std::nullopt;
    }
    const std::string& n = *r.content_length;
    if (n.empty() || n.size() > 19 || !std::all_of(n.begin(), n.end(), [](unsigned char c) { return std::isdigit(c); }))
        return refused(400, "Content-Length \"" + n + "\" is not a byte count");
    if (std::stoull(n) > kMaxBodyBytes)
        return refused(413, "the body is " + n + " bytes: kao edit takes at most " + std::to_string(kMaxBodyBytes));
    return std::nullopt;
}

std::optional<Refusal> RequestGuard::check_token(const std::optional<std::string>& given, const char* where) const {
    if (!given || given->empty())
        return refused(403, std::string("no session token in the ") + where +
                                ": open the address kao edit printed when it started", true);
    if (!same_secret(*given, token_))
        return refused(403, std::string("the session token in the ") + where +
                                " is not this session's (kao edit was started again?): open the address it printed", true);
    return std::nullopt;
}

std::string new_session_token() {
    unsigned char bytes[24];
    if (getrandom(bytes, sizeof bytes, 0) != ssize_t(sizeof bytes))  // the kernel's CSPRNG
        throw std::runtime_error("kao edit: no random bytes for the session token");
    static const char digits[] = "0123456789abcdef";
    std::string token;
    for (const unsigned char b : bytes) {
        token += digits[b >> 4];
        token += digits[b & 0xfu];
    }
    return token;
}

}  // namespace kao
