// Warnings: kao's one way to say that something is doubtful while the work goes on. Each is
// printed on stderr ("kao: warning: FILE: WHERE: WHAT") and handed to the listener, if one is
// set: kao render's batch log makes each a "warning" event.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <utility>

namespace kao {

struct Warning {
    Warning(std::string file_ = "", std::string where_ = "", std::string message_ = "", std::string face_ = "")
        : file(std::move(file_)), where(std::move(where_)), message(std::move(message_)), face(std::move(face_)) {}
    std::string file;     // the file it is about, "" if none
    std::string where;    // a JSON pointer or other place in the file, "" if none
    std::string message;  // what is doubtful
    std::string face;     // the shot's face it is about, "" if none or not known
    std::optional<int> frame;  // the frame it is about, if known
    // "FILE: WHERE: WHAT" with the parts that are there, worded as an InputError is.
    std::string text() const;
};

// Prints `w` on stderr and passes it to the listener; safe from any thread.
void warn(const Warning& w);

// While it lives, every warning is also passed to `listener` (called from the thread that
// warns, one warning at a time). Listeners nest: the previous one is back when this one ends.
class WarningListener {
public:
    explicit WarningListener(std::function<void(const Warning&)> listener);
    ~WarningListener();
    WarningListener(const WarningListener&) = delete;
    WarningListener& operator=(const WarningListener&) = delete;

private:
    std::function<void(const Warning&)> previous_;
};

// While it lives, warnings from this thread that name no face are about `face` (a shot's face
// while it loads).
class WarningFaceScope {
public:
    explicit WarningFaceScope(std::string face);
    ~WarningFaceScope();
    WarningFaceScope(const WarningFaceScope&) = delete;
    WarningFaceScope& operator=(const WarningFaceScope&) = delete;

private:
    std::string previous_;
};

}  // namespace kao
