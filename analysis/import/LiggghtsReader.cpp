// SPDX-License-Identifier: MIT
#include "import/LiggghtsReader.hpp"

#include <cmath>
#include <map>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "import/ColumnLayout.hpp"
#include "import/DumpFrame.hpp"
#include "snapshot/SnapshotIO.hpp"

namespace importer {

namespace {

using snapshot::Vec3;

constexpr double kMaxExactId = 9007199254740992.0; // 2^53: ids beyond are not exact in a double

[[noreturn]] void failAt(const std::string& path, std::size_t line, const std::string& what) {
    throw ImportError(path + ":" + std::to_string(line) + ": " + what);
}

[[noreturn]] void badOption(const std::string& what) { throw ImportError("liggghts import: " + what); }

Vec3 vec(const DumpFrame& f, std::size_t row, int col) {
    return {f.at(row, col), f.at(row, col + 1), f.at(row, col + 2)};
}

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
// a / len component-wise (exact for an axis-aligned a, unlike a * (1 / len))
Vec3 unit(const Vec3& a, double len) { return {a[0] / len, a[1] / len, a[2] / len}; }

std::int64_t idAt(const std::string& path, const DumpFrame& f, std::size_t row, int col) {
    const double v = f.at(row, col);
    if (v != std::floor(v) || v < 0 || v > kMaxExactId)
        failAt(path, f.lineOf(row), "column " + std::to_string(col + 1) + " (" + f.columns[col] +
                                        "): not a valid id: " + std::to_string(v));
    return static_cast<std::int64_t>(v);
}

// The atoms dump's last frame.
DumpFrame lastFrame(const std::string& path) {
    LineReader in(path);
    DumpFrame frame, next;
    bool any = false;
    while (readFrame(in, "ATOMS", next)) {
        std::swap(frame, next);
        any = true;
    }
    if (!any) failAt(path, 1, "no snapshot in the file (empty?)");
    return frame;
}

// The first frame of a dump local with the given timestep.
DumpFrame frameAt(const std::string& path, std::int64_t timestep, const std::string& atomsPath,
                  std::size_t atomsLine) {
    LineReader in(path);
    DumpFrame frame;
    bool any = false;
    while (readFrame(in, "ENTRIES", frame)) {
        any = true;
        if (frame.timestep == timestep) return frame;
    }
    if (!any) failAt(path, 1, "no snapshot in the file (empty?)");
    failAt(path, frame.timestepLine,
           "timestep " + std::to_string(frame.timestep) + " differs from the atoms dump's " +
               std::to_string(timestep) + " (" + atomsPath + ":" + std::to_string(atomsLine) +
               "); no snapshot of this file has that timestep");
}

ColumnLayout layoutOf(const std::string& path, const DumpFrame& f, const std::string& spec, const char* option) {
    const int k = static_cast<int>(f.columns.size());
    if (!spec.empty()) {
        ColumnLayout l = parseColumnLayout(spec);
        if (l.width != k)
            failAt(path, f.headerLine,
                   "the layout \"" + l.keywords + "\" has " + std::to_string(l.width) + " columns, the dump has " +
                       std::to_string(k));
        return l;
    }
    if (auto l = layoutForWidth(k)) return *l;
    failAt(path, f.headerLine,
           "cannot tell the meaning of " + std::to_string(k) + " columns (known: 12, 13, 18, 19, 21, 22); give the " +
               "compute's keywords explicitly (" + option + ")");
}

snapshot::Particles readAtoms(const std::string& path, const DumpFrame& f, double defaultDensity,
                              std::unordered_map<std::int64_t, std::size_t>& index) {
    const auto need = [&](const char* name) {
        const int c = f.find(name);
        if (c < 0) failAt(path, f.headerLine, std::string("missing column '") + name + "' in ITEM: ATOMS");
        return c;
    };
    // all three of a vector or none
    const auto triple = [&](const char* a, const char* b, const char* c) {
        const int ia = f.find(a), ib = f.find(b), ic = f.find(c);
        if (ia < 0 && ib < 0 && ic < 0) return -1;
        if (ia < 0 || ib < 0 || ic < 0 || ib != ia + 1 || ic != ia + 2)
            failAt(path, f.headerLine,
                   std::string("columns ") + a + " " + b + " " + c + " must all be present, in this order, or none");
        return ia;
    };
    const int cId = need("id"), cX = need("x"), cY = need("y"), cZ = need("z"), cR = need("radius");
    const int cV = triple("vx", "vy", "vz"), cW = triple("omegax", "omegay", "omegaz");
    const int cMass = f.find("mass"), cDensity = f.find("density");
    snapshot::Particles p;
    const std::size_t n = f.rows;
    p.id.resize(n);
    p.position.resize(n);
    p.radius.resize(n);
    p.velocity.assign(n, Vec3{0, 0, 0});
    p.angularVelocity.assign(n, Vec3{0, 0, 0});
    if (cMass >= 0) p.mass.resize(n);
    else p.density.resize(n);
    index.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        p.id[i] = idAt(path, f, i, cId);
        const auto [it, fresh] = index.emplace(p.id[i], i);
        if (!fresh)
            failAt(path, f.lineOf(i),
                   "atom id " + std::to_string(p.id[i]) + " appears twice (first at line " +
                       std::to_string(f.lineOf(it->second)) + ")");
        p.position[i] = {f.at(i, cX), f.at(i, cY), f.at(i, cZ)};
        p.radius[i] = f.at(i, cR);
        if (!(p.radius[i] > 0)) failAt(path, f.lineOf(i), "radius must be positive");
        if (cV >= 0) p.velocity[i] = vec(f, i, cV);
        if (cW >= 0) p.angularVelocity[i] = vec(f, i, cW);
        double& m = cMass >= 0 ? p.mass[i] : p.density[i];
        m = cMass >= 0 ? f.at(i, cMass) : cDensity >= 0 ? f.at(i, cDensity) : defaultDensity;
        if (!(m > 0)) failAt(path, f.lineOf(i), cMass >= 0 ? "mass must be positive" : "density must be positive");
    }
    return p;
}

// Force on id1 and its normal / tangential split (dumped when present, else from force).
void forcesOf(const DumpFrame& f, std::size_t row, const ColumnLayout& l, const Vec3& n, Vec3& fn, Vec3& ft) {
    if (l.forceNormal >= 0 && l.forceTangential >= 0) {
        fn = vec(f, row, l.forceNormal);
        ft = vec(f, row, l.forceTangential);
        return;
    }
    const Vec3 total = vec(f, row, l.force);
    fn = scale(n, dot(total, n));
    ft = sub(total, fn);
}

void readPairs(const std::string& path, const DumpFrame& f, const ColumnLayout& l, const snapshot::Particles& p,
               const std::unordered_map<std::int64_t, std::size_t>& index, double mu, snapshot::Contacts& c) {
    std::map<std::pair<std::int64_t, std::int64_t>, std::size_t> seen;
    for (std::size_t r = 0; r < f.rows; ++r) {
        const std::int64_t a = idAt(path, f, r, l.id), b = idAt(path, f, r, l.id + 1);
        const auto ia = index.find(a), ib = index.find(b);
        if (ia == index.end()) failAt(path, f.lineOf(r), "id1 " + std::to_string(a) + " is not in the atoms dump");
        if (ib == index.end()) failAt(path, f.lineOf(r), "id2 " + std::to_string(b) + " is not in the atoms dump");
        if (a == b) failAt(path, f.lineOf(r), "contact of atom " + std::to_string(a) + " with itself");
        if (f.at(r, l.id + 2) != 0)
            failAt(path, f.lineOf(r), "contact across a periodic boundary: periodic LIGGGHTS domains are not supported");
        const auto [it, fresh] = seen.emplace(std::make_pair(std::min(a, b), std::max(a, b)), r);
        if (!fresh)
            failAt(path, f.lineOf(r),
                   "contact (" + std::to_string(a) + ", " + std::to_string(b) + ") listed twice (first at line " +
                       std::to_string(f.lineOf(it->second)) + ")");
        const Vec3 x1 = l.pos >= 0 ? vec(f, r, l.pos) : p.position[ia->second];
        const Vec3 x2 = l.pos >= 0 ? vec(f, r, l.pos + 3) : p.position[ib->second];
        const Vec3 d = sub(x2, x1);
        const double len = std::sqrt(dot(d, d));
        if (!(len > 0) || !std::isfinite(len)) failAt(path, f.lineOf(r), "coincident centres: no contact normal");
        const Vec3 n = unit(d, len);
        Vec3 point;
        if (l.contactPoint >= 0) {
            point = vec(f, r, l.contactPoint);
        } else {
            const double r1 = p.radius[ia->second], r2 = p.radius[ib->second];
            for (int k = 0; k < 3; ++k) point[k] = (x1[k] * r2 + x2[k] * r1) / (r1 + r2);
        }
        Vec3 fn, ft;
        forcesOf(f, r, l, n, fn, ft);
        c.add(a, b, point, n, fn, ft, mu);
    }
}

void readWalls(const std::string& path, const DumpFrame& f, const ColumnLayout& l,
               const std::unordered_map<std::int64_t, std::size_t>& index, double mu, snapshot::Contacts& c) {
    if (l.pos < 0) failAt(path, f.headerLine, "a wall dump needs the pos columns (contact point and centre)");
    std::map<std::tuple<std::int64_t, double, double, double>, std::size_t> seen;
    for (std::size_t r = 0; r < f.rows; ++r) {
        const std::int64_t a = idAt(path, f, r, l.id + 2);
        if (!index.count(a)) failAt(path, f.lineOf(r), "particle id " + std::to_string(a) + " is not in the atoms dump");
        const Vec3 point = vec(f, r, l.pos), centre = vec(f, r, l.pos + 3);
        const auto [it, fresh] = seen.emplace(std::make_tuple(a, point[0], point[1], point[2]), r);
        if (!fresh)
            failAt(path, f.lineOf(r),
                   "wall contact of particle " + std::to_string(a) + " at the same point listed twice (first at line " +
                       std::to_string(f.lineOf(it->second)) + ")");
        const Vec3 d = sub(point, centre);
        const double len = std::sqrt(dot(d, d));
        if (!(len > 0) || !std::isfinite(len)) failAt(path, f.lineOf(r), "contact point at the centre: no normal");
        const Vec3 n = unit(d, len);
        Vec3 fn, ft;
        forcesOf(f, r, l, n, fn, ft);
        c.add(a, snapshot::Contacts::kWallId, point, n, fn, ft, mu);
    }
}

} // namespace

snapshot::Snapshot readLiggghts(const LiggghtsOptions& o) {
    if (!std::isfinite(o.friction) || o.friction < 0) badOption("the friction coefficient must be given (>= 0)");
    if (!std::isfinite(o.density) || !(o.density > 0)) badOption("the default density must be positive");
    if (!std::isfinite(o.timestep) || o.timestep < 0) badOption("the time step must be >= 0");
    if (o.box && !o.wallsStlPath.empty()) badOption("give either the box or the walls STL, not both");
    if (!o.box && o.wallsStlPath.empty()) badOption("the box is required: give it or the walls STL");
    if (o.atomsPath.empty() || o.pairsPath.empty()) badOption("the atoms and pairs dumps are required");
    const std::array<double, 6> box = o.box ? *o.box : readStlBox(o.wallsStlPath);
    for (int a = 0; a < 3; ++a)
        if (!std::isfinite(box[2 * a]) || !std::isfinite(box[2 * a + 1]) || !(box[2 * a] < box[2 * a + 1]))
            badOption("the box must have finite bounds with min < max on each axis");

    const DumpFrame atoms = lastFrame(o.atomsPath);
    std::unordered_map<std::int64_t, std::size_t> index;
    snapshot::Snapshot s;
    s.source = "liggghts";
    s.step = atoms.timestep;
    s.time = static_cast<double>(atoms.timestep) * o.timestep;
    s.domain.boxMin = {box[0], box[2], box[4]};
    s.domain.boxMax = {box[1], box[3], box[5]};
    s.domain.gravity = o.gravity;
    s.particles = readAtoms(o.atomsPath, atoms, o.density, index);
    {
        const DumpFrame pairs = frameAt(o.pairsPath, atoms.timestep, o.atomsPath, atoms.timestepLine);
        const ColumnLayout l = layoutOf(o.pairsPath, pairs, o.pairColumns, "pairColumns / --pair-columns");
        readPairs(o.pairsPath, pairs, l, s.particles, index, o.friction, s.contacts);
    }
    if (!o.wallsPath.empty()) {
        const DumpFrame walls = frameAt(o.wallsPath, atoms.timestep, o.atomsPath, atoms.timestepLine);
        const ColumnLayout l = layoutOf(o.wallsPath, walls, o.wallColumns, "wallColumns");
        readWalls(o.wallsPath, walls, l, index, o.friction, s.contacts);
    }
    try {
        snapshot::validate(s, o.atomsPath);
    } catch (const snapshot::SnapshotError& e) {
        throw ImportError(std::string("liggghts import: the converted snapshot is invalid: ") + e.what());
    }
    return s;
}

} // namespace importer
