// SPDX-License-Identifier: MIT
/*! \file StlBox.cpp
    \brief importer::readStlBox: bounding box of the vertices of an ASCII STL. */
#include <algorithm>
#include <limits>

#include "import/DumpFrame.hpp"
#include "import/LiggghtsReader.hpp"

namespace importer {

std::array<double, 6> readStlBox(const std::string& path) {
    LineReader in(path);
    std::string line;
    bool started = false;
    std::size_t vertices = 0;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    std::array<double, 6> box{kInf, -kInf, kInf, -kInf, kInf, -kInf};
    while (in.next(line)) {
        const auto f = splitFields(line);
        if (f.empty()) continue;
        if (!started) {
            if (f[0] != "solid") in.fail("not an ASCII STL (expected 'solid'; binary STL is not supported)");
            started = true;
            continue;
        }
        if (f[0] != "vertex") continue;
        double v[3] = {};
        if (f.size() != 4 || !parseNumber(f[1], v[0]) || !parseNumber(f[2], v[1]) || !parseNumber(f[3], v[2]))
            in.fail("expected 'vertex X Y Z' with three finite numbers");
        for (int a = 0; a < 3; ++a) {
            box[2 * a] = std::min(box[2 * a], v[a]);
            box[2 * a + 1] = std::max(box[2 * a + 1], v[a]);
        }
        ++vertices;
    }
    if (!started) in.fail("empty file, not an ASCII STL", 1);
    if (vertices < 3) in.fail("fewer than 3 vertices");
    for (int a = 0; a < 3; ++a)
        if (!(box[2 * a] < box[2 * a + 1]))
            in.fail("flat bounding box (no extent along axis " + std::to_string(a) + ")");
    return box;
}

} // namespace importer
