// Errors with context. An InputError is a user's mistake in a file or on the command line: it
// names the file, the place in it (a JSON pointer, a frame, an option) and what was expected, and
// the CLI turns it into exit code 2. Anything else that fails is a RenderError (exit code 1).
#pragma once
#include <stdexcept>
#include <string>

namespace kao {

class InputError : public std::runtime_error {
public:
    // file: the path as the user gave it; where: a JSON pointer or other locator ("" if none).
    InputError(const std::string& file, const std::string& where, const std::string& what)
        : std::runtime_error(format(file, where, what)), file_(file), where_(where), problem_(what) {}
    const std::string& file() const { return file_; }
    const std::string& where() const { return where_; }
    const std::string& problem() const { return problem_; }  // what() without the file and place

private:
    static std::string format(const std::string& file, const std::string& where,
                              const std::string& what) {
        std::string s = file;
        if (!where.empty()) s += (s.empty() ? "" : ": ") + where;
        return s + (s.empty() ? "" : ": ") + what;
    }
    std::string file_, where_, problem_;
};

class RenderError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace kao
