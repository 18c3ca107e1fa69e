// Validated JSON input files (shots, faces, expressions): a syntax pass that locates errors by JSON
// pointer, then JsonField, one value with its pointer, whose checks throw an InputError naming the
// file, the pointer and what was expected.
#pragma once
#include "base/file_read.h"
#include "base/math.h"
#include <nlohmann/json.hpp>
#include <cstddef>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

namespace kao {

// One value of a document and its JSON pointer ("" for the root). It refers into its JsonDocument,
// which must outlive it. Each check either returns or throws InputError(file, pointer, what).
class JsonField {
public:
    JsonField(const nlohmann::json& value, std::string pointer, const std::string& file)
        : value_(value), pointer_(std::move(pointer)), file_(file) {}

    const nlohmann::json& value() const { return value_; }
    const std::string& pointer() const { return pointer_; }
    const std::string& file() const { return file_; }

    [[noreturn]] void fail(const std::string& what) const;
    // Fails with "expected <expectation>, got <the value's JSON, shortened>".
    [[noreturn]] void expected(const std::string& expectation) const;

    // An object whose keys are all among `known`; an unknown key fails at its own pointer with a
    // "did you mean" suggestion (or the list of known keys).
    void expect_object(std::initializer_list<const char*> known, const std::string& expectation) const;
    bool has(const std::string& key) const { return value_.contains(key); }
    JsonField at(const std::string& key) const;
    // The member `key`, failing here with "missing required key" if it is absent.
    JsonField required(const std::string& key, const std::string& expectation) const;

    // An array of `count` elements (any count if 0); its size.
    size_t expect_array(const std::string& expectation, size_t count = 0) const;
    JsonField at(size_t index) const;

    double number(const std::string& expectation) const;      // always finite
    long long integer(const std::string& expectation) const;  // |n| <= 9e15
    std::string string(const std::string& expectation) const;
    bool boolean(const std::string& expectation) const;

    // Typed values, each with its own expectation in the message.
    double positive_number() const;
    double non_negative_number() const;
    int integer_in(long long lo, long long hi, const std::string& expectation) const;
    double number_in(double lo, double hi, const std::string& expectation) const;
    // Three numbers, each read by `element(const JsonField&)`, which fails at the element's pointer.
    template <class Check>
    Vec3d triple(const std::string& expectation, Check element) const {
        expect_array(expectation, 3);
        return Vec3d(element(at(size_t(0))), element(at(size_t(1))), element(at(size_t(2))));
    }
    Vec3d vec3(const std::string& expectation) const;  // three numbers of any value
    Vec3d color() const;                               // [r, g, b], each >= 0
    Vec3d unit_color() const;                          // [r, g, b], each from 0 to 1

private:
    const nlohmann::json& value_;
    std::string pointer_;
    const std::string& file_;
};

// A parsed JSON document that owns its value and file name; root() and the fields reached from it
// refer into it, so it is neither copied nor moved.
class JsonDocument {
public:
    // Parses `text`, read from `file`. A syntax error, a duplicate key or a number too large for a
    // double is an InputError at the pointer being read (with line and column where useful).
    JsonDocument(const std::string& text, std::string file);
    JsonDocument(const JsonDocument&) = delete;
    JsonDocument& operator=(const JsonDocument&) = delete;

    JsonField root() const { return JsonField(value_, "", file_); }

private:
    std::string file_;
    nlohmann::json value_;
};

// The candidate within two edits (a swap of neighbours counts as one) of `name`, or "" if none:
// the "did you mean" of every unknown-name message.
std::string closest_name(const std::string& name, const std::vector<std::string>& candidates);
// The names quoted and joined for a message: "a", "b", "c".
std::string quoted_list(const std::vector<std::string>& names);

// Reads and parses the file at `path`. `kind` names it if it cannot be read: "cannot read the
// <kind>: <reason>", e.g. kind "shot file" (read_text_file, base/file_read.h, for a reader that
// also needs the bytes).
JsonDocument load_json_file(const std::string& path, const std::string& kind);

}  // namespace kao
