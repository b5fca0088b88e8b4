#include "report/variants.h"

#include <stdexcept>
#include <string>

namespace neumip {

const VariantInfo& variantInfo(VariantKind kind) {
    for (const VariantInfo& v : kVariants)
        if (v.kind == kind) return v;
    throw std::logic_error("variantInfo: a VariantKind without an entry in kVariants");
}

VariantKind variantKindOfKey(const std::string& key) {
    std::string keys;
    for (const VariantInfo& v : kVariants) {
        if (key == v.key) return v.kind;
        keys += std::string(keys.empty() ? "" : ", ") + v.key;
    }
    throw std::invalid_argument("no variant '" + key + "' (variants: " + keys + ")");
}

}  // namespace neumip
