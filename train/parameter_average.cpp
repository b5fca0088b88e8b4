#include "train/parameter_average.h"

#include <stdexcept>

namespace neumip::train {

void ParameterAverage::update(const std::vector<torch::Tensor>& parameters, int64_t step) {
    if (!enabled()) return;
    torch::NoGradGuard guard;
    if (average_.empty()) {
        for (const auto& p : parameters) average_.push_back(p.detach().clone());
        fromStep_ = step;
        return;
    }
    if (average_.size() != parameters.size()) throw std::logic_error("ParameterAverage: parameter count changed");
    for (size_t k = 0; k < parameters.size(); ++k) average_[k].lerp_(parameters[k].detach(), 1.0 - decay_);
}

void ParameterAverage::copyInto(const std::vector<torch::Tensor>& parameters) const {
    if (average_.empty()) return;
    if (average_.size() != parameters.size()) throw std::logic_error("ParameterAverage: parameter count changed");
    torch::NoGradGuard guard;
    for (size_t k = 0; k < parameters.size(); ++k) parameters[k].copy_(average_[k]);
}

}  // namespace neumip::train
