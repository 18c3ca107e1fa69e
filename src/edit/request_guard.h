// RequestGuard: what a request to `kao edit` must show before any route answers it (issue 29).
// The server is on 127.0.0.1, but every web page the user visits can send requests there, and a
// name that resolves to 127.0.0.1 (DNS rebinding) makes a foreign page look like this one. So:
// the Host is 127.0.0.1:PORT or localhost:PORT; a request that carries an Origin carries this
// server's; every API request carries the session's random token (X-Kao-Token), and the page
// itself its ?token= (the address `kao edit` prints); a body is framed by a Content-Length of at
// most kMaxBodyBytes (refused before it is read), and a POST's is application/json. No HTTP
// library here: edit_server hands it the request's facts.
#pragma once
#include <cstddef>
#include <optional>
#include <string>

namespace kao {

// What the guard reads of a request: its method, path and headers (absent: nullopt).
struct RequestFacts {
    std::string method, path;
    std::optional<std::string> host, origin, content_type, content_length, transfer_encoding;
    std::optional<std::string> token;       // the X-Kao-Token header (API requests)
    std::optional<std::string> page_token;  // the ?token= of the page's own address (GET /)
};

// Why a request is refused: a 4xx status and one line to show. `token` marks a missing or stale
// token, which the page answers with its notice to open the printed address.
struct Refusal {
    int status = 400;
    std::string message;
    bool token = false;
};

class RequestGuard {
public:
    // The largest body a request may carry: a move is under 100 bytes.
    static constexpr size_t kMaxBodyBytes = 16 * 1024;

    // For the server on 127.0.0.1:`port` whose session's token is `token`.
    RequestGuard(int port, std::string token);

    // nullopt when the request may go on to its route.
    std::optional<Refusal> check(const RequestFacts& r) const;

    const std::string& token() const { return token_; }
    // The address to open: http://127.0.0.1:PORT/?token=TOKEN.
    std::string page_address() const;

private:
    std::optional<Refusal> check_body(const RequestFacts& r) const;
    std::optional<Refusal> check_token(const std::optional<std::string>& given, const char* where) const;

    int port_;
    std::string token_;
};

// A new session's token: 24 bytes from the system's random source, as 48 hex digits.
std::string new_session_token();

}  // namespace kao
