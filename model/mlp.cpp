#include "model/mlp.h"

#include <algorithm>

namespace neumip {

std::vector<float> runMlp(const Mlp& mlp, std::vector<float> x) {
    for (size_t k = 0; k < mlp.layers.size(); ++k) {
        const DenseLayer& l = mlp.layers[k];
        std::vector<float> y(l.outputs);
        for (int o = 0; o < l.outputs; ++o) {
            float sum = l.bias[o];
            for (int i = 0; i < l.inputs; ++i) sum += l.w(o, i) * x[i];
            y[o] = k + 1 < mlp.layers.size() ? std::max(sum, 0.0f) : sum;
        }
        x = std::move(y);
    }
    return x;
}

}  // namespace neumip
