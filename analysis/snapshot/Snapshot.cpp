// SPDX-License-Identifier: MIT
#include "snapshot/Snapshot.hpp"

#include <cmath>

namespace snapshot {

double Particles::massOf(std::size_t i) const {
    if (!mass.empty()) return mass[i];
    const double r = radius[i];
    return density[i] * 4.0 / 3.0 * M_PI * r * r * r;
}

} // namespace snapshot
