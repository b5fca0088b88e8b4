#include "json/field_reader.h"

#include <cmath>
#include <fstream>

#include <fmt/format.h>

namespace neumip {
using nlohmann::json;

json readJsonFile(const std::filesystem::path& file, RaiseError raise, const std::string& hint) {
    std::ifstream in(file);
    if (!in) raise(file.string() + (std::filesystem::exists(file) ? ": cannot open" : ": not found" + hint));
    try {
        return json::parse(in);
    } catch (const json::exception& e) {
        raise(fmt::format("{}: not valid JSON: {}", file.string(), e.what()));
    }
    return {};  // not reached: `raise` throws
}

JsonField::JsonField(std::string file, RaiseError raise, const json& value, std::string path)
    : file_(std::move(file)), raise_(raise), value_(&value), path_(std::move(path)) {}

void JsonField::fail(const std::string& what) const {
    raise_(path_.empty() ? fmt::format("{}: {}", file_, what) : fmt::format("{}: field \"{}\": {}", file_, path_, what));
    throw std::logic_error(what);  // not reached: `raise` throws
}

const JsonField& JsonField::object() const {
    if (!value_->is_object()) fail("must be an object");
    return *this;
}

bool JsonField::has(const char* key) const { return object().value_->contains(key); }

JsonField JsonField::child(const char* key) const {
    static const json absent;
    auto it = value_->is_object() ? value_->find(key) : value_->end();
    return JsonField(file_, raise_, value_->is_object() && it != value_->end() ? *it : absent,
                     path_.empty() ? std::string(key) : path_ + "." + key);
}

JsonField JsonField::operator[](const char* key) const {
    if (!has(key)) child(key).fail("missing");
    return child(key);
}

std::optional<JsonField> JsonField::find(const char* key) const {
    if (!has(key)) return std::nullopt;
    return child(key);
}

void JsonField::onlyKeys(std::initializer_list<std::string_view> known) const {
    object();
    for (auto it = value_->begin(); it != value_->end(); ++it) {
        bool found = false;
        for (std::string_view k : known) found = found || it.key() == k;
        if (found) continue;
        std::string list;
        for (std::string_view k : known) list += (list.empty() ? "" : ", ") + std::string(k);
        child(it.key().c_str()).fail("unknown key (known: " + list + ")");
    }
}

const JsonField& JsonField::array() const {
    if (!value_->is_array()) fail("must be an array");
    return *this;
}

size_t JsonField::size() const { return array().value_->size(); }

JsonField JsonField::operator[](size_t index) const {
    if (index >= size()) fail(fmt::format("has no element {}", index));
    return JsonField(file_, raise_, (*value_)[index], fmt::format("{}[{}]", path_, index));
}

int JsonField::integer() const {
    if (!value_->is_number_integer()) fail("must be an integer");
    const int64_t i = value_->get<int64_t>();
    if (value_->is_number_unsigned() ? value_->get<uint64_t>() > uint64_t(INT32_MAX) : i < INT32_MIN || i > INT32_MAX)
        fail("is too large");
    return int(i);
}

int JsonField::integer(int lo, int hi) const {
    const int i = integer();
    if (i < lo || i > hi) fail(fmt::format("{} is outside {}..{}", i, lo, hi));
    return i;
}

double JsonField::number() const {
    if (!value_->is_number()) fail("must be a number");
    const double d = value_->get<double>();
    if (!std::isfinite(d)) fail("must be finite");
    return d;
}

double JsonField::number(double lo, double hi) const {
    const double d = number();
    if (d < lo || d > hi) fail(fmt::format("must be in [{}, {}], got {}", lo, hi, d));
    return d;
}

std::string JsonField::string() const {
    if (!value_->is_string()) fail("must be a string");
    return value_->get<std::string>();
}

bool JsonField::boolean() const {
    if (!value_->is_boolean()) fail("must be true or false");
    return value_->get<bool>();
}

std::vector<float> JsonField::numbers() const {
    if (!value_->is_array()) fail("must be an array of numbers");
    std::vector<float> out;
    out.reserve(value_->size());
    for (size_t i = 0; i < value_->size(); ++i) {
        const json& e = (*value_)[i];
        if (!e.is_number()) (*this)[i].fail("must be a number");
        const double d = e.get<double>();
        if (!std::isfinite(d)) (*this)[i].fail("is NaN or infinite");
        out.push_back(float(d));
    }
    return out;
}

}  // namespace neumip
