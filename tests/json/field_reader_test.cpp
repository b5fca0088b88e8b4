// The shared JSON field reader: every error names the file and the field's path, unknown keys are
// refused, and each format's own exception type is thrown.
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "json/field_reader.h"

namespace neumip {
namespace {

using nlohmann::json;

struct FormatError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The message of the FormatError that `read` throws ("" when none).
template <class F>
std::string errorOf(F read) {
    try {
        read();
    } catch (const FormatError& e) {
        return e.what();
    }
    return "";
}

TEST(JsonFieldReader, ErrorsNameTheFileAndThePath) {
    const json doc = json::parse(R"({"a": {"b": [1, {"c": "x"}, 2.5]}, "n": 3})");
    const JsonField root("f.json", raiseError<FormatError>, doc);
    EXPECT_EQ(root["a"]["b"][size_t(1)]["c"].string(), "x");
    EXPECT_EQ(root["n"].integer(0, 10), 3);
    EXPECT_EQ(errorOf([&] { root["a"]["b"][size_t(1)]["c"].integer(); }), "f.json: field \"a.b[1].c\": must be an integer");
    EXPECT_EQ(errorOf([&] { root["a"]["d"]; }), "f.json: field \"a.d\": missing");
    EXPECT_EQ(errorOf([&] { root["a"]["b"][size_t(2)].integer(); }), "f.json: field \"a.b[2]\": must be an integer");
    EXPECT_EQ(errorOf([&] { root["n"].integer(4, 10); }), "f.json: field \"n\": 3 is outside 4..10");
    EXPECT_EQ(errorOf([&] { root["a"]["b"][size_t(5)]; }), "f.json: field \"a.b\": has no element 5");
    EXPECT_EQ(errorOf([&] { root["a"]["b"].numbers(); }), "f.json: field \"a.b[1]\": must be a number");
    EXPECT_EQ(errorOf([&] { root["n"]["x"]; }), "f.json: field \"n\": must be an object");
    const json array = json::array();
    EXPECT_EQ(errorOf([&] { JsonField("g.json", raiseError<FormatError>, array).object(); }), "g.json: must be an object");
}

TEST(JsonFieldReader, UnknownKeysAreRefused) {
    const json doc = json::parse(R"({"known": 1, "knwon": 2})");
    const JsonField root("f.json", raiseError<FormatError>, doc, "shots[3]");
    const std::string message = errorOf([&] { root.onlyKeys({"known", "other"}); });
    EXPECT_EQ(message.rfind("f.json: field \"shots[3].knwon\": unknown key", 0), 0u) << message;
    EXPECT_NE(message.find("known, other"), std::string::npos) << "the message lists the known keys: " << message;
    EXPECT_EQ(errorOf([&] { root.onlyKeys({"known", "knwon"}); }), "");
}

TEST(JsonFieldReader, OptionalFieldsAndValues) {
    const json doc = json::parse(R"({"b": true, "s": "t", "v": [0.5, -1]})");
    const JsonField root("f.json", raiseError<FormatError>, doc);
    EXPECT_FALSE(root.find("missing").has_value());
    EXPECT_FALSE(root.has("missing"));
    EXPECT_TRUE(root.child("missing").isNull());
    EXPECT_EQ(root.child("missing").path(), "missing");
    EXPECT_TRUE(root.find("b")->boolean());
    EXPECT_EQ(root["v"].numbers(), (std::vector<float>{0.5f, -1.0f}));
    EXPECT_EQ(errorOf([&] { root["v"][size_t(1)].number(0, 1); }).rfind("f.json: field \"v[1]\": must be in [0, 1], got -1", 0), 0u);
    EXPECT_EQ(errorOf([&] { root["s"].boolean(); }), "f.json: field \"s\": must be true or false");
    EXPECT_EQ(errorOf([&] { root["b"].string(); }), "f.json: field \"b\": must be a string");
}

TEST(JsonFieldReader, FileErrors) {
    const auto dir = std::filesystem::temp_directory_path() / "neumip-json-tests";
    std::filesystem::create_directories(dir);
    const auto missing = dir / "missing.json";
    std::filesystem::remove(missing);
    EXPECT_EQ(errorOf([&] { readJsonFile(missing, raiseError<FormatError>, " (hint)"); }), missing.string() + ": not found (hint)");
    std::ofstream(dir / "broken.json") << "{\"a\": ";
    const std::string broken = errorOf([&] { readJsonFile(dir / "broken.json", raiseError<FormatError>); });
    EXPECT_EQ(broken.rfind((dir / "broken.json").string() + ": not valid JSON: ", 0), 0u) << broken;
    std::ofstream(dir / "good.json") << "{\"a\": 1}";
    EXPECT_EQ(readJsonFile(dir / "good.json", raiseError<FormatError>)["a"], 1);
}

}  // namespace
}  // namespace neumip
