#pragma once
// One JSON field reader for every file format of the project (material.json, scene scripts,
// material sources, dataset.json). Every error is one line that names the file and the field:
//   FILE: field "a.b[2].c": what is wrong
// (`FILE: what` for the document itself). Objects list the keys they allow, so a misspelt key is
// refused instead of falling back to a default. Each format throws its own exception type.
#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace neumip {

// Throws the format's exception with `message`; must not return.
using RaiseError = void (*)(const std::string& message);
template <class E>
[[noreturn]] void raiseError(const std::string& message) {
    throw E(message);
}

// Reads and parses `file`: "FILE: not found{hint}" when it does not exist, "FILE: cannot open",
// "FILE: not valid JSON: ...".
nlohmann::json readJsonFile(const std::filesystem::path& file, RaiseError raise, const std::string& hint = "");

// A value of a document and its path from the root. Refers to the value: the document must outlive it.
class JsonField {
public:
    // `file` names the document in errors; `path` is where `value` stands in it ("" for the root).
    JsonField(std::string file, RaiseError raise, const nlohmann::json& value, std::string path = "");

    const nlohmann::json& value() const { return *value_; }
    const std::string& path() const { return path_; }
    const std::string& file() const { return file_; }
    [[noreturn]] void fail(const std::string& what) const;

    // Objects: a member's path is "path.key".
    const JsonField& object() const;                       // fails unless this is an object
    bool has(const char* key) const;                        // the key is present (this must be an object)
    JsonField operator[](const char* key) const;            // the member; "missing" when absent
    std::optional<JsonField> find(const char* key) const;   // the member, or none when absent
    void onlyKeys(std::initializer_list<std::string_view> known) const;  // "unknown key" otherwise
    JsonField child(const char* key) const;                 // a path for a member, present or not

    // Arrays: an element's path is "path[i]".
    const JsonField& array() const;  // fails unless this is an array
    size_t size() const;             // of an array
    JsonField operator[](size_t index) const;

    // Values, with the error naming this field when the type or range is wrong.
    bool isNull() const { return value_->is_null(); }
    int integer() const;
    int integer(int lo, int hi) const;
    double number() const;  // finite
    double number(double lo, double hi) const;
    std::string string() const;
    bool boolean() const;
    std::vector<float> numbers() const;  // an array of finite numbers

private:
    std::string file_;
    RaiseError raise_;
    const nlohmann::json* value_;
    std::string path_;
};

}  // namespace neumip
