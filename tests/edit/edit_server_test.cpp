// EditServer: every route answered over HTTP on 127.0.0.1 (a free port), with httplib's client.
#include "edit/edit_server.h"
#include "edit/page_files.h"
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>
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
};

TEST(EditServer, ServesThePageStateMovesAndViews) {
    RunningServer s;
    ASSERT_GT(s.port, 0);
    httplib::Client client("127.0.0.1", s.port);
    client.set_read_timeout(60, 0);

    auto page = client.Get("/");
    ASSERT_TRUE(page);
    EXPECT_EQ(page->status, 200);
    EXPECT_NE(page->body.find("<title>kao edit</title>"), std::string::npos);
    auto js = client.Get("/page/editor.js");
    ASSERT_TRUE(js);
    EXPECT_EQ(js->status, 200);
    EXPECT_EQ(js->body, std::string(find_page_file("editor.js")->bytes));
    EXPECT_EQ(js->get_header_value("Content-Type"), "text/javascript; charset=utf-8");
    EXPECT_EQ(client.Get("/page/nothing.js")->status, 404);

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
    httplib::Client loopback("127.0.0.1", s.port);
    EXPECT_TRUE(loopback.Get("/api/state"));
    httplib::Client other("127.0.0.2", s.port);  // loopback too, but not the bound address
    other.set_connection_timeout(2, 0);
    EXPECT_FALSE(other.Get("/api/state"));
}

}  // namespace
}  // namespace kao
