// tools/bench --edit: moves and views through kao edit's own server, timed from the client.
#include "edit_latency.h"
#include "base/exit_codes.h"
#include "base/stopwatch.h"
#include "edit/edit_server.h"
#include <httplib.h>
#include <nlohmann/json.hpp>
#include <sys/resource.h>
#include <tbb/task_arena.h>
#include <algorithm>
#include <atomic>
#include <iostream>
#include <stdexcept>
#include <thread>

namespace kao {

namespace {

// Landmarks the series moves, on the front and the side photo: nose, mouth, chin, eyes, cheeks.
const std::pair<const char*, const char*> kMoved[] = {{"front", "prn"}, {"front", "ch_l"}, {"front", "sn"},
                                                     {"side", "prn"},  {"front", "gn"},   {"front", "ex_r"},
                                                     {"side", "li"},   {"front", "zy_l"}, {"front", "al_r"}};

struct Timed {
    std::vector<double> move, view, total;
    void add(const Timed& t) {
        move.insert(move.end(), t.move.begin(), t.move.end());
        view.insert(view.end(), t.view.begin(), t.view.end());
        total.insert(total.end(), t.total.begin(), t.total.end());
    }
};

// This process's processor time so far, every thread's, user and system.
double cpu_seconds() {
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    const auto sec = [](const timeval& t) { return double(t.tv_sec) + double(t.tv_usec) * 1e-6; };
    return sec(ru.ru_utime) + sec(ru.ru_stime);
}

double at_fraction(std::vector<double> t, double f) {
    std::sort(t.begin(), t.end());
    return t[std::min(t.size() - 1, size_t(f * double(t.size())))];
}

nlohmann::json figures(const Timed& t) {
    return {{"moves", t.total.size()},
            {"move_to_view_seconds_median", at_fraction(t.total, 0.5)},
            {"move_to_view_seconds_p95", at_fraction(t.total, 0.95)},
            {"move_to_view_seconds_max", at_fraction(t.total, 1.0)},
            {"move_seconds_median", at_fraction(t.move, 0.5)},
            {"view_seconds_median", at_fraction(t.view, 0.5)}};
}

// The page's client: the token on every request.
struct Page {
    httplib::Client client;
    nlohmann::json state;
    Page(int port, const std::string& token) : client("127.0.0.1", port) {
        client.set_read_timeout(120, 0);
        client.set_default_headers({{"X-Kao-Token", token}});
        state = nlohmann::json::parse(answer(client.Get("/api/state")));
    }
    static std::string answer(const httplib::Result& r) {
        if (!r) throw std::runtime_error("kao edit did not answer: " + httplib::to_string(r.error()));
        if (r->status != 200) throw std::runtime_error("kao edit answered " + std::to_string(r->status) + ": " + r->body);
        return r->body;
    }
    // Move k of a series: landmark k % 9, out by 3 px on even rounds and back on odd ones.
    void move_and_view(int k, Timed* timed) {
        const auto& [photo, name] = kMoved[size_t(k) % std::size(kMoved)];
        const nlohmann::json at = state["photos"][photo]["points"][name];
        const double dx = (k / int(std::size(kMoved))) % 2 == 0 ? 3.0 : -3.0;
        const nlohmann::json move = {{"photo", photo}, {"name", name}, {"x", at[0].get<double>() + dx}, {"y", at[1]}};
        Stopwatch clock;
        state = nlohmann::json::parse(answer(client.Post("/api/move", move.dump(), "application/json")));
        const double move_seconds = clock.lap();
        if (!state["built"].get<bool>()) throw std::runtime_error(std::string("the face did not build after moving ") + name);
        answer(client.Get("/api/view.png?yaw=0.0&pitch=0.0&view=textured&expression=&weight=0&g=" +
                          std::to_string(state["generation"].get<long>())));
        const double view_seconds = clock.lap();
        if (!timed) return;
        timed->move.push_back(move_seconds);
        timed->view.push_back(view_seconds);
        timed->total.push_back(move_seconds + view_seconds);
    }
};

int measure(const EditLatencyOptions& o) {
    EditSession session(o.face);
    EditServer server(session);
    const int port = server.bind(0);
    std::thread serving([&] { server.serve(); });
    nlohmann::json j;
    try {
        Page page(port, server.token());
        page.move_and_view(0, nullptr);  // warm-up: first allocations, TBB's threads
        page.move_and_view(1, nullptr);
        Timed quiet, refitting;
        const double cpu0 = cpu_seconds();
        for (int k = 0; k < o.moves; ++k) page.move_and_view(k, &quiet);
        const double cpu_per_move = (cpu_seconds() - cpu0) / o.moves;
        // The same moves while the head refits in the background (a refit at a time, each
        // asked as the page asks it): the moves answered while one ran.
        for (int k = 0, refits = 0; int(refitting.total.size()) < o.moves && refits < 4 * o.moves; ++refits) {
            std::atomic<bool> fitted{false};
            std::thread refit([&] {
                Page(port, server.token()).client.Post("/api/refit", "{}", "application/json");
                fitted = true;
            });
            while (!fitted && int(refitting.total.size()) < o.moves) {
                Timed one;
                page.move_and_view(k++, &one);
                if (page.state["refitting"].get<bool>()) refitting.add(one);
            }
            refit.join();
        }
        const nlohmann::json q = figures(quiet), r = figures(refitting);
        j = {{"face", o.face},
             {"view_size", EditOptions{}.view_size},
             {"threads", tbb::this_task_arena::max_concurrency()},
             {"edit_move_to_view_seconds_p95", q["move_to_view_seconds_p95"]},
             {"edit_move_to_view_seconds_median", q["move_to_view_seconds_median"]},
             {"target_seconds_p95", 0.100},
             // The processor time a move and its view take (server and client, every thread):
             // what a busy machine's other work does not change.
             {"edit_cpu_seconds_per_move_and_view", cpu_per_move},
             {"quiet", q},
             {"during_refit", r},
             {"edit_move_to_view_during_refit_seconds_p95", r["move_to_view_seconds_p95"]}};
    } catch (...) {
        server.stop();
        serving.join();
        throw;
    }
    server.stop();
    serving.join();
    std::cout << j.dump() << std::endl;
    return 0;
}

}  // namespace

int run_edit_latency(const EditLatencyOptions& options) {
    return run_with_exit_codes("kao_bench --edit", [&] { return measure(options); });
}

}  // namespace kao
