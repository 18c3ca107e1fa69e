// EditServer: every route answered over HTTP on 127.0.0.1 (a free port), with httplib's client;
// and the attacks of issue 29 refused (a foreign page's text/plain POST, a rebound Host, a huge
// body, a crowd of idle connections), each leaving the session and the file as they were.
#include "edit/edit_server.h"
#include "edit/page_files.h"
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>
#include <atomic>
#include <filesystem>
#include <thread>

namespace kao {
namespace {

namespace fs = std::filesystem;

struct RunningServer {
    test::ScratchDir dir{"edit_server"};
    std::unique_ptr<EditSession> session;
    std::unique_ptr<EditServer> server;
    std::thread thread;
    int port = 0;

    RunningServer() {
        const fs::path lee = fs::path(KAO_SOURCE_DIR) / "scenes/faces/lee";
        for (const char* f : {"face.json", "front.png", "side.png"}) fs::copy_file(lee / f, dir / f);
        EditOptions o;
        o.view_size = 64;
        session = std::make_unique<EditSession>((dir / "face.json").string(), o);
        server = std::make_unique<EditServer>(*session);
        port = server->bind(0);
        thread = std::thread([this] { server->serve(); });
    }
    ~RunningServer() {
        server->stop();
        thread.join();
    }
    // A client as the page is one: every request with the session's token.
    httplib::Client client() const {
        httplib::Client c("127.0.0.1", port);
        c.set_read_timeout(60, 0);
        c.set_default_headers({{"X-Kao-Token", server->token()}});
        return c;
    }
    nlohmann::json state() const { return nlohmann::json::parse(client().Get("/api/state")->body); }
    std::string file() const { return test::slurp(dir / "face.json"); }
};

const char* kMovePrn = "{\"photo\": \"front\", \"name\": \"prn\", \"x\": 560, \"y\": 390}";

// A refusal as the guard makes it: its status, and a one-line JSON error.
void expect_refused(const httplib::Result& r, int status, const std::string& says) {
    ASSERT_TRUE(r) << "no answer: " << httplib::to_string(r.error());
    EXPECT_EQ(r->status, status) << r->body;
    const nlohmann::json j = nlohmann::json::parse(r->body, nullptr, false);
    ASSERT_TRUE(j.is_object() && j.contains("error")) << r->body;
    EXPECT_NE(j["error"].get<std::string>().find(says), std::string::npos) << r->body;
    EXPECT_EQ(r->body.find('\n'), std::string::npos);
}

// A TCP connection to 127.0.0.1:`port`, as a client that writes what it likes.
int raw_connection(int port) {
    const int s = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(uint16_t(port));
    ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    if (::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
        ::close(s);
        return -1;
    }
    return s;
}

// Everything the server sends on `s` until it closes it.
std::string read_to_close(int s) {
    std::string got;
    char buf[4096];
    for (ssize_t n; (n = ::recv(s, buf, sizeof buf, 0)) > 0;) got.append(buf, size_t(n));
    return got;
}

TEST(EditServer, ServesThePageStateMovesAndViews) {
    RunningServer s;
    ASSERT_GT(s.port, 0);
    httplib::Client client = s.client();

    auto page = client.Get("/?token=" + s.server->token());
    ASSERT_TRUE(page);
    EXPECT_EQ(page->status, 200);
    EXPECT_NE(page->body.find("<title>kao edit</title>"), std::string::npos);
    EXPECT_EQ(s.server->page_address(), "http://127.0.0.1:" + std::to_string(s.port) + "/?token=" + s.server->token());
    auto js = client.Get("/page/editor.js");
    ASSERT_TRUE(js);
    EXPECT_EQ(js->status, 200);
    EXPECT_EQ(js->body, std::string(find_page_file("editor.js")->bytes));
    EXPECT_EQ(js->get_header_value("Content-Type"), "text/javascript; charset=utf-8");
    expect_refused(client.Get("/page/nothing.js"), 404, "nothing.js");
    expect_refused(client.Get("/nowhere"), 404, "no such route");

    auto state = client.Get("/api/state");
    ASSERT_TRUE(state);
    const nlohmann::json st = nlohmann::json::parse(state->body);
    EXPECT_EQ(st["photos"]["front"]["width"], 1103);
    EXPECT_TRUE(st["built"].get<bool>());
    EXPECT_FALSE(st["photos"]["front"]["outline"].empty());

    auto photo = client.Get("/api/photo/side");
    ASSERT_TRUE(photo);
    EXPECT_EQ(photo->get_header_value("Content-Type"), "image/png");
    EXPECT_EQ(photo->body.size(), fs::file_size(fs::path(KAO_SOURCE_DIR) / "scenes/faces/lee/side.png"));

    auto view = client.Get("/api/view.png?yaw=30&pitch=10&view=zebra");
    ASSERT_TRUE(view);
    EXPECT_EQ(view->status, 200);
    EXPECT_EQ(view->get_header_value("Content-Type"), "image/png");
    EXPECT_EQ(view->body.substr(1, 3), "PNG");
    EXPECT_EQ(client.Get("/api/view.png?view=wire")->status, 400);
    EXPECT_EQ(client.Get("/api/view.png?yaw=abc")->status, 400);

    auto bad = client.Post("/api/move", "{\"photo\": \"top\", \"name\": \"prn\", \"x\": 1, \"y\": 2}", "application/json");
    ASSERT_TRUE(bad);
    EXPECT_EQ(bad->status, 400);
    EXPECT_NE(nlohmann::json::parse(bad->body)["error"].get<std::string>().find("front"), std::string::npos);
    EXPECT_EQ(client.Post("/api/move", "not json", "application/json")->status, 400);

    auto moved = client.Post("/api/move", "{\"photo\": \"front\", \"name\": \"prn\", \"x\": 544.5, \"y\": 383}", "application/json");
    ASSERT_TRUE(moved);
    ASSERT_EQ(moved->status, 200);
    nlohmann::json after = nlohmann::json::parse(moved->body);
    EXPECT_EQ(after["photos"]["front"]["points"]["prn"], nlohmann::json({544.5, 383.0}));
    EXPECT_TRUE(after["dirty"].get<bool>());
    EXPECT_GT(after["generation"].get<int>(), st["generation"].get<int>());

    after = nlohmann::json::parse(client.Post("/api/undo", "", "application/json")->body);
    EXPECT_FALSE(after["dirty"].get<bool>());
    after = nlohmann::json::parse(client.Post("/api/redo", "", "application/json")->body);
    EXPECT_TRUE(after["dirty"].get<bool>());
    after = nlohmann::json::parse(client.Post("/api/save", "", "application/json")->body);
    EXPECT_FALSE(after["dirty"].get<bool>());
    const nlohmann::json saved = nlohmann::json::parse(test::slurp(s.dir / "face.json"));
    EXPECT_EQ(saved["photos"]["front"]["points"]["prn"], nlohmann::json({544.5, 383.0}));
}

TEST(EditServer, ListensOnLoopbackOnly) {
    RunningServer s;
    // Every address of this machine but loopback is refused: the server is bound to 127.0.0.1.
    EXPECT_TRUE(s.client().Get("/api/state"));
    httplib::Client other("127.0.0.2", s.port);  // loopback too, but not the bound address
    other.set_connection_timeout(2, 0);
    EXPECT_FALSE(other.Get("/api/state"));
}

TEST(EditServer, ACrossOriginTextPlainMoveAndSaveChangeNothing) {
    // What any web page in the same browser can send without asking: a "simple" cross-origin
    // POST (text/plain, no custom header), so without the token.
    RunningServer s;
    const std::string file = s.file();
    const nlohmann::json before = s.state();
    httplib::Client foreign("127.0.0.1", s.port);
    const httplib::Headers from_evil{{"Origin", "http://evil.example"}};
    expect_refused(foreign.Post("/api/move", from_evil, kMovePrn, "text/plain"), 403, "evil.example");
    expect_refused(foreign.Post("/api/save", from_evil, "", "text/plain"), 403, "evil.example");
    // Each defence alone: a foreign Origin with the token and JSON, text/plain from the page's
    // own origin with the token, and JSON without the token.
    httplib::Client page = s.client();
    expect_refused(page.Post("/api/move", from_evil, kMovePrn, "application/json"), 403, "evil.example");
    expect_refused(page.Post("/api/move", kMovePrn, "text/plain"), 415, "application/json");
    const auto no_token = foreign.Post("/api/move", kMovePrn, "application/json");
    expect_refused(no_token, 403, "no session token");
    EXPECT_TRUE(nlohmann::json::parse(no_token->body)["token_refused"].get<bool>());
    httplib::Client stale("127.0.0.1", s.port);
    stale.set_default_headers({{"X-Kao-Token", new_session_token()}});
    expect_refused(stale.Post("/api/save", "{}", "application/json"), 403, "not this session's");
    expect_refused(stale.Get("/api/state"), 403, "not this session's");
    // Nothing moved, nothing written; the page's own requests still answered.
    const nlohmann::json after = s.state();
    EXPECT_EQ(after["photos"]["front"]["points"]["prn"], before["photos"]["front"]["points"]["prn"]);
    EXPECT_FALSE(after["dirty"].get<bool>());
    EXPECT_FALSE(after["can_undo"].get<bool>());
    EXPECT_EQ(s.file(), file);
    EXPECT_EQ(page.Post("/api/move", kMovePrn, "application/json")->status, 200);
}

TEST(EditServer, AForeignHostIsRefused) {
    // DNS rebinding: evil.example resolves to 127.0.0.1, so its page's requests arrive here
    // from "its own" origin, with its name as the Host.
    RunningServer s;
    const std::string file = s.file();
    httplib::Client page = s.client();
    const std::string port = ":" + std::to_string(s.port);
    for (const std::string& host : {std::string("evil.example"), "evil.example" + port}) {
        const httplib::Headers rebound{{"Host", host}, {"Origin", "http://" + host}};
        expect_refused(page.Get("/api/state", rebound), 403, host);
        expect_refused(page.Get("/api/view.png", rebound), 403, host);
        expect_refused(page.Post("/api/move", rebound, kMovePrn, "application/json"), 403, host);
        expect_refused(page.Post("/api/save", rebound, "{}", "application/json"), 403, host);
        const auto root = page.Get("/?token=" + s.server->token(), {{"Host", host}});
        ASSERT_TRUE(root);
        EXPECT_EQ(root->status, 403);
        EXPECT_EQ(root->body.find("<title>kao edit</title>"), std::string::npos);
    }
    EXPECT_FALSE(s.state()["dirty"].get<bool>());
    EXPECT_EQ(s.file(), file);
    const auto local = page.Get("/api/state", {{"Host", "localhost" + port}});
    ASSERT_TRUE(local);
    EXPECT_EQ(local->status, 200);
}

TEST(EditServer, AHugeBodyIsRefusedBeforeItIsRead) {
    // A valid move padded to 300 MB: the server answers 413 from the headers and closes,
    // without reading (or keeping) the body, and the move is not made.
    RunningServer s;
    const std::string file = s.file();
    const int c = raw_connection(s.port);
    ASSERT_GE(c, 0);
    const size_t total = size_t(300) << 20;  // the body's bytes: the move, then spaces
    const std::string head = "POST /api/move HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(s.port) +
                             "\r\nX-Kao-Token: " + s.server->token() +
                             "\r\nContent-Type: application/json\r\nContent-Length: " + std::to_string(total) + "\r\n\r\n";
    std::atomic<size_t> sent{0};  // of the body
    std::thread sender([&] {
        const std::string start = head + kMovePrn;
        ::send(c, start.data(), start.size(), MSG_NOSIGNAL);
        sent = start.size() - head.size();
        const std::string spaces(1 << 20, ' ');
        while (sent < total) {
            const ssize_t n = ::send(c, spaces.data(), std::min(spaces.size(), total - sent), MSG_NOSIGNAL);
            if (n <= 0) break;  // the server closed the connection
            sent += size_t(n);
        }
    });
    const std::string answer = read_to_close(c);
    sender.join();
    ::close(c);
    EXPECT_EQ(answer.rfind("HTTP/1.1 413", 0), 0u) << answer.substr(0, 200);
    EXPECT_NE(answer.find("{\"error\":\"the body is 314572800 bytes"), std::string::npos) << answer;
    EXPECT_LT(sent.load(), total / 2);  // it stopped reading: the rest never went out
    EXPECT_FALSE(s.state()["dirty"].get<bool>());
    EXPECT_EQ(s.file(), file);
    EXPECT_EQ(s.client().Post("/api/move", kMovePrn, "application/json")->status, 200);
}

TEST(EditServer, IdleHalfSentConnectionsDoNotStarveIt) {
    // 64 connections that send half a request and then nothing: the page's next request is
    // answered while they wait, and the server closes each of them itself.
    RunningServer s;
    std::vector<int> idle;
    const std::string half = "GET /api/state HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(s.port) + "\r\n";
    for (int i = 0; i < 64; ++i) {
        const int c = raw_connection(s.port);
        ASSERT_GE(c, 0);
        ::send(c, half.data(), half.size(), MSG_NOSIGNAL);
        idle.push_back(c);
    }
    httplib::Client page = s.client();
    page.set_connection_timeout(5, 0);
    page.set_read_timeout(5, 0);  // against the 40 s a crowd of 64 held the old server
    const auto r = page.Get("/api/state");
    ASSERT_TRUE(r) << httplib::to_string(r.error());
    EXPECT_EQ(r->status, 200);
    // Each idle connection ends from the server's side, soon after it went quiet.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(EditServer::kIdleSeconds + 8);
    for (const int c : idle) {
        pollfd p{c, POLLIN, 0};
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        EXPECT_EQ(::poll(&p, 1, int(std::max<long>(0, long(left.count())))), 1);
        EXPECT_EQ(read_to_close(c).find("200 OK"), std::string::npos);  // never answered as if whole
        ::close(c);
    }
}

TEST(EditServer, ThePageAddressWithoutTheTokenIsANoticeToOpenThePrintedOne) {
    RunningServer s;
    httplib::Client browser("127.0.0.1", s.port);
    for (const std::string& query : {std::string(), std::string("?token="), "?token=" + new_session_token()}) {
        const auto r = browser.Get("/" + query);
        ASSERT_TRUE(r);
        EXPECT_EQ(r->status, 403);
        EXPECT_EQ(r->get_header_value("Content-Type"), "text/html; charset=utf-8");
        EXPECT_NE(r->body.find("Open that address"), std::string::npos) << r->body;
        EXPECT_EQ(r->body.find("{{message}}"), std::string::npos);
        EXPECT_EQ(r->body.find(s.server->token()), std::string::npos);  // it never gives the token away
    }
    EXPECT_NE(browser.Get("/")->body.find("no session token"), std::string::npos);
    EXPECT_NE(browser.Get("/?token=" + new_session_token())->body.find("not this session's"), std::string::npos);
    const auto good = browser.Get("/?token=" + s.server->token());
    ASSERT_TRUE(good);
    EXPECT_EQ(good->status, 200);
    EXPECT_NE(good->get_header_value("Content-Security-Policy").find("frame-ancestors 'none'"), std::string::npos);
}

TEST(EditServer, MovesAreAnsweredWhileTheHeadRefits) {
    RunningServer s;
    httplib::Client page = s.client();
    ASSERT_EQ(page.Post("/api/move", kMovePrn, "application/json")->status, 200);
    ASSERT_FALSE(s.state()["head_fitted"].get<bool>());
    nlohmann::json refitted;
    std::atomic<bool> answered{false};
    std::thread refit([&] {
        refitted = nlohmann::json::parse(s.client().Post("/api/refit", "{}", "application/json")->body);
        answered = true;
    });
    bool refitting = false;
    while (!answered && !(refitting = s.state()["refitting"].get<bool>())) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (!refitting) {
        refit.join();
        FAIL() << "the refit was answered before any state showed it running";
    }
    // Answered while the fit runs: its state says so.
    const auto moved = page.Post("/api/move", "{\"photo\": \"front\", \"name\": \"sn\", \"x\": 540, \"y\": 414}", "application/json");
    ASSERT_EQ(moved->status, 200);
    const nlohmann::json during = nlohmann::json::parse(moved->body);
    EXPECT_TRUE(during["refitting"].get<bool>());
    EXPECT_TRUE(during["built"].get<bool>());
    refit.join();
    // The fit was of the points before sn moved: its head is taken, refitted again later.
    EXPECT_FALSE(refitted["refitting"].get<bool>());
    EXPECT_FALSE(refitted["head_fitted"].get<bool>());
    EXPECT_GT(refitted["generation"].get<int>(), during["generation"].get<int>());
    EXPECT_EQ(refitted["photos"]["front"]["points"]["sn"], nlohmann::json({540.0, 414.0}));
    const nlohmann::json again = nlohmann::json::parse(page.Post("/api/refit", "{}", "application/json")->body);
    EXPECT_TRUE(again["head_fitted"].get<bool>());
}

}  // namespace
}  // namespace kao
