// EditServer: the routes of `kao edit` over cpp-httplib.
#include "edit/edit_server.h"
#include "base/error.h"
#include "base/file_read.h"
#include "edit/page_files.h"
#include <httplib.h>
#include <sys/socket.h>
#include <functional>
#include <future>
#include <iterator>
#include <mutex>
#include <optional>

namespace kao {

namespace {

std::string content_type(const std::string& name) {
    const auto ends = [&](const std::string& ext) {
        return name.size() >= ext.size() && name.compare(name.size() - ext.size(), ext.size(), ext) == 0;
    };
    if (ends(".html")) return "text/html; charset=utf-8";
    if (ends(".js")) return "text/javascript; charset=utf-8";
    if (ends(".css")) return "text/css; charset=utf-8";
    if (ends(".png")) return "image/png";
    if (ends(".jpg") || ends(".jpeg")) return "image/jpeg";
    return "application/octet-stream";
}

void send_error(httplib::Response& res, int status, const std::string& message, bool token_refused = false) {
    res.status = status;
    nlohmann::json body{{"error", message}};
    if (token_refused) body["token_refused"] = true;
    res.set_content(body.dump(), "application/json");
}

void send_page_file(httplib::Response& res, const PageFile& f) {
    res.set_content(f.bytes.data(), f.bytes.size(), content_type(f.name).c_str());
}

// The page's own headers: it runs in no frame (clickjacking), its scripts and images come from
// this server alone (the views as blob: URLs), and its address, token and all, goes nowhere.
void set_page_headers(httplib::Response& res) {
    res.set_header("Content-Security-Policy",
                   "default-src 'self'; img-src 'self' blob:; frame-ancestors 'none'; base-uri 'none'; form-action 'none'");
}

// What the guard reads of a request.
std::optional<std::string> header(const httplib::Request& req, const char* key) {
    if (!req.has_header(key)) return std::nullopt;
    return req.get_header_value(key);
}

RequestFacts facts_of(const httplib::Request& req) {
    RequestFacts f;
    f.method = req.method;
    f.path = req.path;
    f.host = header(req, "Host");
    f.origin = header(req, "Origin");
    f.content_type = header(req, "Content-Type");
    f.content_length = header(req, "Content-Length");
    f.transfer_encoding = header(req, "Transfer-Encoding");
    f.token = header(req, "X-Kao-Token");
    if (req.has_param("token")) f.page_token = req.get_param_value("token");
    return f;
}

// The page's address with a missing or stale token: a page of its own, saying what to open.
void send_token_page(httplib::Response& res, const Refusal& why) {
    const PageFile* f = find_page_file("token.html");
    std::string html(f->bytes);
    const std::string slot = "{{message}}";
    std::string text;  // the message as HTML text
    for (char c : why.message) text += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
    html.replace(html.find(slot), slot.size(), text);
    res.status = why.status;
    set_page_headers(res);
    res.set_content(html, "text/html; charset=utf-8");
}

double number_param(const httplib::Request& req, const char* key, double fallback) {
    if (!req.has_param(key)) return fallback;
    const std::string v = req.get_param_value(key);
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (v.empty() || *end != '\0' || !std::isfinite(x))
        throw InputError("view.png", key, "expected a number, got \"" + v + "\"");
    return x;
}

ViewRequest view_request(const httplib::Request& req) {
    ViewRequest v;
    v.yaw_deg = number_param(req, "yaw", 0);
    v.pitch_deg = number_param(req, "pitch", 0);
    const std::string kind = req.has_param("view") ? req.get_param_value("view") : "textured";
    if (kind != "textured" && kind != "zebra") throw InputError("view.png", "view", "expected textured or zebra, got \"" + kind + "\"");
    v.kind = kind == "zebra" ? ViewKind::Zebra : ViewKind::Textured;
    if (req.has_param("expression")) v.expression = req.get_param_value("expression");
    v.weight = number_param(req, "weight", 0);
    if (v.weight < 0 || v.weight > 1) throw InputError("view.png", "weight", "expected a weight from 0 to 1");
    return v;
}

void move_point(EditSession& session, const std::string& body) {
    const nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
    if (!j.is_object() || !j.contains("photo") || !j.contains("name") || !j.contains("x") || !j.contains("y") ||
        !j["photo"].is_string() || !j["name"].is_string() || !j["x"].is_number() || !j["y"].is_number())
        throw InputError("move", "", "expected {\"photo\": \"front\"|\"side\", \"name\": landmark, \"x\": px, \"y\": px}");
    const std::string photo = j["photo"];
    if (photo != "front" && photo != "side") throw InputError("move", "photo", "expected \"front\" or \"side\"");
    session.move_point(photo == "front", j["name"], Vec2d(j["x"].get<double>(), j["y"].get<double>()));
}

// httplib's server with room for more connections waiting to be accepted: Debian's library
// listens with a backlog of 5 (CPPHTTPLIB_LISTEN_BACKLOG, fixed when it was built), so a crowd of
// connections arriving at once has the kernel drop the next ones and their clients retry a
// second later. Listening again on the bound socket (the server's own, protected) widens it.
class Listener : public httplib::Server {
public:
    static constexpr int kBacklog = 256;
    void widen_backlog() { ::listen(svr_sock_, kBacklog); }
};

}  // namespace

struct EditServer::Routes {
    Routes(EditSession& s, std::string t) : session(s), token(std::move(t)) {
        limit_connections();
        guard_requests();
        add();
    }
    EditSession& session;
    const std::string token;
    std::optional<RequestGuard> guard;  // bind() makes it: it needs the port
    std::mutex mutex;  // the session answers one request at a time
    Listener server;

    // `handle` under the session's lock, after a finished refit is taken in; an InputError is a
    // 400 with its message.
    template <class Handle>
    void answer_locked(httplib::Response& res, Handle handle) {
        const std::lock_guard<std::mutex> lock(mutex);
        try {
            session.take_refit();
            handle();
        } catch (const InputError& e) {
            send_error(res, 400, e.what());
        } catch (const std::exception& e) {
            send_error(res, 500, e.what());
        }
    }
    template <class Handle>
    httplib::Server::Handler locked(Handle handle) {
        return [this, handle](const httplib::Request& req, httplib::Response& res) {
            answer_locked(res, [&] { handle(req, res); });
        };
    }
    void send_state(httplib::Response& res) { res.set_content(session.state().dump(), "application/json"); }
    void limit_connections();
    void guard_requests();
    void add();
};

// Idle and slow connections cannot hold the server: each connection carries one request (so a
// body refused unread is never read as the next request), a connection that sends nothing for
// kIdleSeconds is closed, and enough threads wait for connections that a crowd of idle ones
// leaves threads for the page.
void EditServer::Routes::limit_connections() {
    server.new_task_queue = [] { return new httplib::ThreadPool(kConnectionThreads); };
    server.set_keep_alive_max_count(1);
    server.set_keep_alive_timeout(kIdleSeconds);
    server.set_read_timeout(kIdleSeconds, 0);
    server.set_write_timeout(kIdleSeconds * 5, 0);
    server.set_payload_max_length(RequestGuard::kMaxBodyBytes);  // the guard refuses first; this is the library's own
    server.set_default_headers({{"Cache-Control", "no-store"}, {"X-Content-Type-Options", "nosniff"},
                                {"Referrer-Policy", "no-referrer"}});
}

// Before any route and before its body is read: the guard's checks.
void EditServer::Routes::guard_requests() {
    server.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
        const std::optional<Refusal> refusal = guard->check(facts_of(req));
        if (!refusal) return httplib::Server::HandlerResponse::Unhandled;
        if (refusal->token && req.path == "/") send_token_page(res, *refusal);
        else send_error(res, refusal->status, refusal->message, refusal->token);
        return httplib::Server::HandlerResponse::Handled;
    });
    // Errors the library makes itself (no such route, a malformed request) get a message too.
    server.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
        if (!res.body.empty()) return;
        send_error(res, res.status, res.status == 404 ? "no such route: " + req.method + " " + req.path
                                                      : "the request could not be read (HTTP " + std::to_string(res.status) + ")");
    });
}

void EditServer::Routes::add() {
    server.Get("/", [](const httplib::Request&, httplib::Response& res) {
        set_page_headers(res);
        send_page_file(res, *find_page_file("index.html"));
    });
    server.Get(R"(/page/([A-Za-z0-9_.-]+))", [](const httplib::Request& req, httplib::Response& res) {
        const PageFile* f = find_page_file(req.matches[1]);
        if (!f) return send_error(res, 404, "no page file " + std::string(req.matches[1]));
        send_page_file(res, *f);
    });
    server.Get("/api/state", locked([this](const httplib::Request&, httplib::Response& res) { send_state(res); }));
    server.Post("/api/move", locked([this](const httplib::Request& req, httplib::Response& res) {
                    move_point(session, req.body);
                    send_state(res);
                }));
    // The session's own actions: each answers with the state after it.
    const std::pair<const char*, std::function<void(EditSession&)>> actions[] = {
        {"/api/undo", [](EditSession& s) { s.undo(); }},
        {"/api/redo", [](EditSession& s) { s.redo(); }},
        {"/api/save", [](EditSession& s) { s.save(); }}};
    for (const auto& [path, action] : actions)
        server.Post(path, locked([this, action = action](const httplib::Request&, httplib::Response& res) {
                        action(session);
                        send_state(res);
                    }));
    // The refit waits for the fit without the lock: moves and views go on meanwhile.
    server.Post("/api/refit", [this](const httplib::Request&, httplib::Response& res) {
        std::shared_future<void> done;
        answer_locked(res, [&] { done = session.start_refit(); });
        if (done.valid()) done.wait();
        answer_locked(res, [&] { send_state(res); });
    });
    server.Get("/api/view.png", locked([this](const httplib::Request& req, httplib::Response& res) {
                   const ViewRequest view = view_request(req);
                   if (!session.preview().built()) return send_error(res, 409, "the face is not built yet");
                   const std::vector<unsigned char> png = session.view_png(view);
                   res.set_content(reinterpret_cast<const char*>(png.data()), png.size(), "image/png");
               }));
    server.Get(R"(/api/photo/(front|side))", locked([this](const httplib::Request& req, httplib::Response& res) {
                   const std::string path = session.photo_file(req.matches[1] == "front");
                   std::string bytes;
                   try {
                       bytes = read_text_file(path, "photo");
                   } catch (const InputError&) {
                       return send_error(res, 404, "cannot read " + path);
                   }
                   res.set_content(bytes, content_type(path).c_str());
               }));
}

EditServer::EditServer(EditSession& session, std::string token)
    : routes_(std::make_unique<Routes>(session, std::move(token))) {}

EditServer::~EditServer() = default;

int EditServer::bind(int port) {
    const char* host = "127.0.0.1";  // this machine only: the page edits files
    if (port == 0) {
        port = routes_->server.bind_to_any_port(host);
        if (port <= 0) throw InputError("--port", "", "cannot bind a free port on 127.0.0.1");
    } else if (!routes_->server.bind_to_port(host, port)) {
        throw InputError("--port", "", "cannot bind 127.0.0.1:" + std::to_string(port) + " (in use?)");
    }
    routes_->server.widen_backlog();
    routes_->guard.emplace(port, routes_->token);
    return port;
}

std::string EditServer::page_address() const { return routes_->guard ? routes_->guard->page_address() : ""; }

const std::string& EditServer::token() const { return routes_->token; }

void EditServer::serve() { routes_->server.listen_after_bind(); }

void EditServer::stop() { routes_->server.stop(); }

}  // namespace kao
