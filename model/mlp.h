#pragma once
// Forward pass of a fully connected network: ReLU between layers, none after the last.
#include <vector>

#include "material/material.h"

namespace neumip {

std::vector<float> runMlp(const Mlp& mlp, std::vector<float> x);

}  // namespace neumip
