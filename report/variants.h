#pragma once
// The report's variants as data: what each one is, how it is named in the tables and the CSV,
// and which tables it appears in. Code tells variants apart by VariantKind, never by name or order.
#include <string>

namespace neumip {

enum class VariantKind {
    NeuMip,         // the shipped model: half-float latents, specialised shader
    FloatLatents,   // the same with float latents
    GeneralShader,  // the same with the general shader (nothing left out)
    OffsetOff,      // the neural offset switched off
    ClassicPom,     // the non-neural baseline (docs/classic.md)
};

struct VariantInfo {
    VariantKind kind;
    const char* name;           // in report.md and results.csv (report/plot.py keys its markers by it)
    const char* key;            // on neumip-report's command line (--variants)
    bool sameImagesAsNeuMip;    // renders what NeuMip renders: left out of the inside/outside table
    bool detailed;              // a column of the per-view and per-level tables and of the pictures
    bool forSizeVariants;       // made for the size variants of materials/variants/ too
};

// Every kind, in the order the tables list them per material.
inline constexpr VariantInfo kVariants[] = {
    {VariantKind::NeuMip, "NeuMIP", "neumip", false, true, true},
    {VariantKind::FloatLatents, "float latents", "float-latents", true, false, false},
    {VariantKind::GeneralShader, "general shader", "general-shader", true, false, false},
    {VariantKind::OffsetOff, "offset off", "offset-off", false, true, false},
    {VariantKind::ClassicPom, "classic POM", "classic", false, true, false},
};

const VariantInfo& variantInfo(VariantKind kind);
// The kind whose key is `key`; throws std::invalid_argument naming the keys otherwise.
VariantKind variantKindOfKey(const std::string& key);
inline std::string variantName(VariantKind kind) { return variantInfo(kind).name; }

}  // namespace neumip
