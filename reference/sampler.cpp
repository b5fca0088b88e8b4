#include "reference/sampler.h"

#include <stdexcept>

namespace neumip::reference {

SamplerKind parseSamplerKind(const std::string& name) {
    if (name == "independent") return SamplerKind::Independent;
    if (name == "sobol") return SamplerKind::Sobol;
    throw std::invalid_argument("unknown sampler '" + name + "' (independent or sobol)");
}

namespace sobol {
namespace {

struct Matrices {
    uint32_t v[kDimensions][32];
    Matrices() {
        // (degree s, coefficients a, initial m_1 .. m_s) of dimensions 2 .. 5 of Joe and Kuo.
        struct Polynomial { int s; uint32_t a; uint32_t m[3]; };
        const Polynomial polynomials[kDimensions - 1] = {{1, 0, {1}}, {2, 1, {1, 3}}, {3, 1, {1, 3, 1}}, {3, 2, {1, 1, 1}}};
        for (int k = 0; k < 32; ++k) v[0][k] = 1u << (31 - k);
        for (int d = 1; d < kDimensions; ++d) {
            const Polynomial& p = polynomials[d - 1];
            for (int k = 0; k < 32; ++k) {
                if (k < p.s) {
                    v[d][k] = p.m[k] << (31 - k);
                } else {
                    uint32_t x = v[d][k - p.s] ^ (v[d][k - p.s] >> p.s);
                    for (int j = 1; j < p.s; ++j)
                        if ((p.a >> (p.s - 1 - j)) & 1u) x ^= v[d][k - j];
                    v[d][k] = x;
                }
            }
        }
    }
};

const Matrices& matrices() {
    static const Matrices m;
    return m;
}

}  // namespace

uint32_t dimension(int d, uint32_t i) {
    const uint32_t* v = matrices().v[d];
    uint32_t r = 0;
    for (int k = 0; i; i >>= 1, ++k)
        if (i & 1u) r ^= v[k];
    return r;
}

}  // namespace sobol

const char* samplerName(SamplerKind kind) { return kind == SamplerKind::Independent ? "independent" : "sobol"; }

}  // namespace neumip::reference
