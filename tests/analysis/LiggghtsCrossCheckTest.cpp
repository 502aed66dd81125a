// SPDX-License-Identifier: MIT
// Cross-check against LIGGGHTS's own computes on the real small packing of the liggghts_small fixture,
// converted with `fluidise convert` and analysed with `fluidise analyse` (the whole chain a user runs).
//  - Z of the whole bed from our contact list = mean of LIGGGHTS's compute contact/atom (c_cn).
//  - Love-Weber stress of the whole bed = -(sum over atoms of c_sa)/V. Conversion: c_sa is compute
//    stress/atom pair, in Pa m^3 (stress times volume), compression negative, c_sa_ab(i) =
//    -(1/2) sum_j (x_i - x_j)_a F_ij,b; summed over all atoms it is sum over contacts of
//    (x_j - x_i)_a F_ij,b, which is minus our V sigma_ab (compression positive). V = wall box area x
//    (bed top - floor), the volume our whole-bed row uses. Only particle-particle forces on both sides.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "RunCli.hpp"
#include "snapshot/SnapshotIO.hpp"

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

const std::string kDir = FLUIDISE_LIGGGHTS_SMALL_DIR;

struct AtomSums {
    std::size_t n = 0;
    double cn = 0.0;
    std::array<double, 6> sa{};
};

//! Sums c_cn and c_sa[1..6] of a LIGGGHTS dump custom file (columns found by header name).
AtomSums sumAtoms(const std::string& path) {
    std::ifstream is(path);
    EXPECT_TRUE(is) << path;
    AtomSums s;
    std::string line;
    std::map<std::string, int> col;
    while (std::getline(is, line)) {
        if (line.rfind("ITEM: ATOMS", 0) == 0) {
            std::istringstream h(line.substr(11));
            std::string name;
            for (int k = 0; h >> name; ++k) col[name] = k;
            continue;
        }
        if (col.empty()) continue;
        std::istringstream row(line);
        std::vector<double> v;
        for (double x; row >> x;) v.push_back(x);
        if (v.size() < col.size()) continue;
        ++s.n;
        s.cn += v[col.at("c_cn")];
        for (int c = 0; c < 6; ++c) s.sa[c] += v[col.at("c_sa[" + std::to_string(c + 1) + "]")];
    }
    return s;
}

//! Converts the fixture packing and analyses it once; a failure fails every test (not skipped).
struct Chain {
    fs::path work;
    std::string error;
    Json result;
    Chain() {
        work = fs::temp_directory_path() / ("fluidise-liggghts-" + std::to_string(::getpid()));
        fs::create_directories(work);
        const auto r = clitest::run("convert liggghts '" + kDir + "/atoms.dump' '" + kDir + "/pairs.dump' '" + kDir +
                                        "/walls.dump' -o small.h5 --friction 0.3 --walls-stl '" + kDir + "/walls.stl'",
                                    work.string());
        if (r.code != 0) {
            error = "convert: " + r.err;
            return;
        }
        const auto a = clitest::run("analyse small.h5 --layers 4 --format json", work.string());
        if (a.code != 0) {
            error = "analyse: " + a.err;
            return;
        }
        result = Json::parse(a.out);
    }
    ~Chain() { fs::remove_all(work); }
};

const Chain& chain() {
    static const Chain c;
    return c;
}

} // namespace

// Reference: mean of c_cn over all atoms. Both are ratios of the same integers (2 N_c / N_p) when every
// LIGGGHTS contact carries a compressive normal force (a settled packing): 1e-12 absolute, rounding only.
TEST(LiggghtsCrossCheck, CoordinationEqualsContactAtomMean) {
    ASSERT_TRUE(chain().error.empty()) << chain().error;
    const Json& result = chain().result;
    const auto atoms = sumAtoms(kDir + "/atoms.dump");
    ASSERT_GT(atoms.n, 100u);
    const auto& bed = result["snapshots"][0]["bed"];
    EXPECT_EQ(bed["N_p"].get<std::size_t>(), atoms.n);
    EXPECT_NEAR(bed["Z"].get<double>(), atoms.cn / atoms.n, 1e-12);
    // per layer: the incidences of the layers add up to those of the bed
    double inc = 0.0;
    for (const auto& l : result["snapshots"][0]["layers"]) inc += 2.0 * l["N_c"].get<double>();
    EXPECT_NEAR(inc, atoms.cn, 1e-9);
}

// Reference: -(sum of c_sa)/V, all six components. Tolerance 1e-8 of sigma_zz: the dumps print forces
// and c_sa with 11 significant digits and positions with 13 (relative rounding ~5e-11 per term, summed
// over ~600 contacts of mostly one sign).
TEST(LiggghtsCrossCheck, StressEqualsStressAtomSum) {
    ASSERT_TRUE(chain().error.empty()) << chain().error;
    const Json& result = chain().result;
    const auto atoms = sumAtoms(kDir + "/atoms.dump");
    const auto& bed = result["snapshots"][0]["bed"];
    // V: the wall box as converted (from walls.stl) times the bed height of the whole-bed row
    const auto snap = snapshot::readSnapshot((chain().work / "small.h5").string());
    const auto& lo = snap.domain.boxMin;
    const auto& hi = snap.domain.boxMax;
    const double V = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (bed["z_max"].get<double>() - bed["z_min"].get<double>());
    const auto& sigma = bed["sigma"];
    const double szz = sigma["zz"].get<double>();
    ASSERT_GT(szz, 0.0); // compression positive under gravity
    const char* keys[6] = {"xx", "yy", "zz", "xy", "xz", "yz"};
    for (int c = 0; c < 6; ++c)
        EXPECT_NEAR(sigma[keys[c]].get<double>(), -atoms.sa[c] / V, 1e-8 * szz) << keys[c];
}
