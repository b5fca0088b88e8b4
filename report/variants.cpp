#include "report/variants.h"

#include <stdexcept>

namespace neumip {

const VariantInfo& variantInfo(VariantKind kind) {
    for (const VariantInfo& v : kVariants)
        if (v.kind == kind) return v;
    throw std::logic_error("variantInfo: a VariantKind without an entry in kVariants");
}

}  // namespace neumip
