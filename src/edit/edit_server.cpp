// EditServer: the routes of `kao edit` over cpp-httplib.
#include "edit/edit_server.h"
#include "base/error.h"
#include "edit/page_files.h"
#include <httplib.h>
#include <fstream>
#include <functional>
#include <iterator>
#include <mutex>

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

void send_error(httplib::Response& res, int status, const std::string& message) {
    res.status = status;
    res.set_content(nlohmann::json{{"error", message}}.dump(), "application/json");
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

}  // namespace

struct EditServer::Routes {
    explicit Routes(EditSession& s) : session(s) {}
    EditSession& session;
    std::mutex mutex;  // the session answers one request at a time
    httplib::Server server;

    // `handle` under the session's lock; an InputError is a 400 with its message.
    template <class Handle>
    httplib::Server::Handler locked(Handle handle) {
        return [this, handle](const httplib::Request& req, httplib::Response& res) {
            const std::lock_guard<std::mutex> lock(mutex);
            try {
                handle(req, res);
            } catch (const InputError& e) {
                send_error(res, 400, e.what());
            } catch (const std::exception& e) {
                send_error(res, 500, e.what());
            }
        };
    }
    void send_state(httplib::Response& res) { res.set_content(session.state().dump(), "application/json"); }
    void add();
};

void EditServer::Routes::add() {
    server.Get("/", [](const httplib::Request&, httplib::Response& res) {
        const PageFile* f = find_page_file("index.html");
        res.set_content(f->bytes.data(), f->bytes.size(), content_type(f->name).c_str());
    });
    server.Get(R"(/page/([A-Za-z0-9_.-]+))", [](const httplib::Request& req, httplib::Response& res) {
        const PageFile* f = find_page_file(req.matches[1]);
        if (!f) return send_error(res, 404, "no page file " + std::string(req.matches[1]));
        res.set_content(f->bytes.data(), f->bytes.size(), content_type(f->name).c_str());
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
        {"/api/save", [](EditSession& s) { s.save(); }},
        {"/api/refit", [](EditSession& s) { s.refit_head(); }}};
    for (const auto& [path, action] : actions)
        server.Post(path, locked([this, action = action](const httplib::Request&, httplib::Response& res) {
                        action(session);
                        send_state(res);
                    }));
    server.Get("/api/view.png", locked([this](const httplib::Request& req, httplib::Response& res) {
                   const ViewRequest view = view_request(req);
                   if (!session.preview().built()) return send_error(res, 409, "the face is not built yet");
                   const std::vector<unsigned char> png = session.view_png(view);
                   res.set_content(reinterpret_cast<const char*>(png.data()), png.size(), "image/png");
               }));
    server.Get(R"(/api/photo/(front|side))", locked([this](const httplib::Request& req, httplib::Response& res) {
                   const std::string path = session.photo_file(req.matches[1] == "front");
                   std::ifstream in(path, std::ios::binary);
                   const std::string bytes((std::istreambuf_iterator<char>(in)), {});
                   if (!in && bytes.empty()) return send_error(res, 404, "cannot read " + path);
                   res.set_content(bytes, content_type(path).c_str());
               }));
}

EditServer::EditServer(EditSession& session) : routes_(std::make_unique<Routes>(session)) { routes_->add(); }

EditServer::~EditServer() = default;

int EditServer::bind(int port) {
    const char* host = "127.0.0.1";  // this machine only: the page edits files
    if (port == 0) {
        const int bound = routes_->server.bind_to_any_port(host);
        if (bound <= 0) throw InputError("--port", "", "cannot bind a free port on 127.0.0.1");
        return bound;
    }
    if (!routes_->server.bind_to_port(host, port))
        throw InputError("--port", "", "cannot bind 127.0.0.1:" + std::to_string(port) + " (in use?)");
    return port;
}

void EditServer::serve() { routes_->server.listen_after_bind(); }

void EditServer::stop() { routes_->server.stop(); }

}  // namespace kao
