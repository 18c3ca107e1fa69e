// RequestGuard: which requests reach `kao edit`'s routes, and what each refusal says.
#include "edit/request_guard.h"
#include <gtest/gtest.h>
#include <set>

namespace kao {
namespace {

const std::string kToken = "0123456789abcdef0123456789abcdef0123456789abcdef";

// A request the page itself sends: a POST of a move, from its own origin, with the token.
RequestFacts page_move() {
    RequestFacts r;
    r.method = "POST";
    r.path = "/api/move";
    r.host = "127.0.0.1:8017";
    r.origin = "http://127.0.0.1:8017";
    r.content_type = "application/json";
    r.content_length = "60";
    r.token = kToken;
    return r;
}

// The guard refuses `r` with `status`, its message naming `what`.
void expect_refusal(const RequestGuard& g, const RequestFacts& r, int status, const std::string& what) {
    const auto refusal = g.check(r);
    ASSERT_TRUE(refusal) << what;
    EXPECT_EQ(refusal->status, status) << what;
    EXPECT_NE(refusal->message.find(what), std::string::npos) << refusal->message;
}

int status_of(const RequestGuard& g, const RequestFacts& r) {
    const auto refusal = g.check(r);
    return refusal ? refusal->status : 0;
}

TEST(RequestGuard, ThePagesOwnRequestsPass) {
    const RequestGuard g(8017, kToken);
    EXPECT_FALSE(g.check(page_move()));
    RequestFacts r = page_move();
    r.host = "localhost:8017";
    r.origin = "http://localhost:8017";
    r.content_type = "application/json; charset=utf-8";
    EXPECT_FALSE(g.check(r));
    RequestFacts view;  // an image fetched by the page: a GET without Origin or body
    view.method = "GET";
    view.path = "/api/view.png";
    view.host = "127.0.0.1:8017";
    view.token = kToken;
    EXPECT_FALSE(g.check(view));
    RequestFacts file = view;  // the page's script and style need no token
    file.path = "/page/editor.js";
    file.token.reset();
    EXPECT_FALSE(g.check(file));
    RequestFacts page = file;  // the page itself: its address's token
    page.path = "/";
    page.page_token = kToken;
    EXPECT_FALSE(g.check(page));
    EXPECT_EQ(g.page_address(), "http://127.0.0.1:8017/?token=" + kToken);
}

TEST(RequestGuard, AForeignHostIsRefused) {
    const RequestGuard g(8017, kToken);
    for (const char* host : {"evil.example", "evil.example:8017", "127.0.0.1:8018", "127.0.0.1", "localhost.evil.example:8017"}) {
        RequestFacts r = page_move();
        r.host = host;
        expect_refusal(g, r, 403, host);
    }
    RequestFacts none = page_move();
    none.host.reset();
    EXPECT_EQ(status_of(g, none), 403);
}

TEST(RequestGuard, AForeignOriginIsRefused) {
    const RequestGuard g(8017, kToken);
    for (const char* origin : {"http://evil.example", "null", "https://127.0.0.1:8017", "http://127.0.0.1:8018"}) {
        RequestFacts r = page_move();
        r.origin = origin;
        expect_refusal(g, r, 403, origin);
    }
}

TEST(RequestGuard, AMissingOrStaleTokenIsRefusedAsATokenRefusal) {
    const RequestGuard g(8017, kToken);
    RequestFacts missing = page_move();
    missing.token.reset();
    RequestFacts stale = page_move();
    stale.token = "fedcba9876543210fedcba9876543210fedcba9876543210";
    RequestFacts prefix = page_move();
    prefix.token = kToken.substr(0, 47);
    RequestFacts page;
    page.method = "GET";
    page.path = "/";
    page.host = "127.0.0.1:8017";
    page.token = kToken;  // the header does not open the page: its address must carry it
    for (const RequestFacts& r : {missing, stale, prefix, page}) {
        const auto refusal = g.check(r);
        ASSERT_TRUE(refusal) << r.path;
        EXPECT_EQ(refusal->status, 403);
        EXPECT_TRUE(refusal->token);
        EXPECT_NE(refusal->message.find("open the address"), std::string::npos) << refusal->message;
    }
    EXPECT_NE(g.check(missing)->message, g.check(stale)->message);  // missing and stale say which
}

TEST(RequestGuard, APostTakesJsonOnly) {
    const RequestGuard g(8017, kToken);
    for (const char* type : {"text/plain", "application/x-www-form-urlencoded", "multipart/form-data; boundary=x"}) {
        RequestFacts r = page_move();
        r.content_type = type;
        EXPECT_EQ(status_of(g, r), 415) << type;
    }
    RequestFacts none = page_move();
    none.content_type.reset();
    EXPECT_EQ(status_of(g, none), 415);
}

TEST(RequestGuard, ABodyOverTheLimitOrWithoutALengthIsRefused) {
    const RequestGuard g(8017, kToken);
    RequestFacts big = page_move();
    big.content_length = std::to_string(300u << 20);
    EXPECT_EQ(status_of(g, big), 413);
    big.content_length = std::to_string(RequestGuard::kMaxBodyBytes + 1);
    EXPECT_EQ(status_of(g, big), 413);
    big.content_length = std::to_string(RequestGuard::kMaxBodyBytes);
    EXPECT_EQ(status_of(g, big), 0);
    RequestFacts get = page_move();  // a GET's body is refused as well
    get.method = "GET";
    get.path = "/api/state";
    get.content_length = "99999999";
    EXPECT_EQ(status_of(g, get), 413);
    RequestFacts chunked = page_move();
    chunked.content_length.reset();
    chunked.transfer_encoding = "chunked";
    EXPECT_EQ(status_of(g, chunked), 411);
    RequestFacts unframed = page_move();
    unframed.content_length.reset();
    EXPECT_EQ(status_of(g, unframed), 411);
    RequestFacts garbled = page_move();
    garbled.content_length = "12abc";
    EXPECT_EQ(status_of(g, garbled), 400);
    garbled.content_length = "99999999999999999999999";
    EXPECT_EQ(status_of(g, garbled), 400);
}

TEST(RequestGuard, TokensAreNewEachSession) {
    std::set<std::string> seen;
    for (int i = 0; i < 20; ++i) {
        const std::string t = new_session_token();
        EXPECT_EQ(t.size(), 48u);
        EXPECT_EQ(t.find_first_not_of("0123456789abcdef"), std::string::npos) << t;
        seen.insert(t);
    }
    EXPECT_EQ(seen.size(), 20u);
}

}  // namespace
}  // namespace kao
