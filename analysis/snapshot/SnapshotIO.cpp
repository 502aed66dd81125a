// SPDX-License-Identifier: MIT
#include "snapshot/SnapshotIO.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sys/stat.h>

#include "snapshot/Hdf5.hpp"
#include "snapshot/SnapshotSchema.hpp"

namespace snapshot {

namespace {

using h5::Handle;
using h5::fail;
namespace sc = schema;

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 arrays are read and written as (N,3) doubles");

// Rejects what is not an HDF5 file before handing it to the library: the path must be a regular
// file holding the 8-byte HDF5 signature at offset 0 or at a user-block offset 512, 1024, ...
void checkSignature(const std::string& path) {
    struct stat st {};
    if (stat(path.c_str(), &st) != 0) fail(path, "/", std::string("cannot open: ") + std::strerror(errno));
    if (!S_ISREG(st.st_mode)) fail(path, "/", "not a regular file");
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(path, "/", "cannot open for reading");
    static const char kSig[8] = {'\x89', 'H', 'D', 'F', '\r', '\n', '\x1a', '\n'};
    const auto size = static_cast<unsigned long long>(st.st_size);
    for (unsigned long long off = 0; off + 8 <= size; off = off == 0 ? 512 : 2 * off) {
        char buf[8] = {};
        in.seekg(static_cast<std::streamoff>(off));
        if (!in.read(buf, 8)) break;
        if (std::memcmp(buf, kSig, 8) == 0) return;
    }
    fail(path, "/", "not an HDF5 file (no HDF5 signature)");
}

Handle openGroup(const std::string& file, hid_t f, const char* group, bool required) {
    if (H5Lexists(f, group, H5P_DEFAULT) <= 0) {
        if (required) fail(file, group, "missing group");
        return {};
    }
    Handle g(H5Gopen2(f, group, H5P_DEFAULT), H5Gclose);
    if (!g.valid()) fail(file, group, "cannot open as a group");
    return g;
}

// Reads an (N,3) or (N) dataset and checks its row count against the reference dataset's.
std::vector<Vec3> readVec3(const h5::Reader& r, const char* name, std::size_t n, const char* ref) {
    std::size_t rows = 0;
    std::vector<Vec3> v = r.vec3s(name, rows);
    if (rows != n)
        fail(r.file, r.object(name), std::to_string(rows) + " rows, but " + r.object(ref) + " has " + std::to_string(n));
    return v;
}

std::vector<double> readScalars(const h5::Reader& r, const char* name, std::size_t n, const char* ref) {
    std::size_t rows = 0;
    std::vector<double> v = r.doubles(name, 0, rows);
    if (rows != n)
        fail(r.file, r.object(name), std::to_string(rows) + " rows, but " + r.object(ref) + " has " + std::to_string(n));
    return v;
}

Vec3 attr3(const h5::Reader& r, const char* name) {
    const std::vector<double> v = r.doubleAttr(name, 3);
    return {v[0], v[1], v[2]};
}

void readRoot(const h5::Reader& root, Snapshot& s) {
    const std::string format = root.stringAttr(sc::kAttrFormat);
    if (format != sc::kFormat)
        fail(root.file, root.attrObject(sc::kAttrFormat),
             "is \"" + format + "\", expected \"" + std::string(sc::kFormat) + "\"");
    const std::int64_t version = root.intAttr(sc::kAttrVersion, 1)[0];
    if (version != sc::kVersion)
        fail(root.file, root.attrObject(sc::kAttrVersion),
             "unknown schema version " + std::to_string(version) + " (this reader knows " +
                 std::to_string(sc::kVersion) + ")");
    s.time = root.doubleAttr(sc::kAttrTime, 1)[0];
    s.step = root.intAttr(sc::kAttrStep, 1)[0];
    s.source = root.stringAttr(sc::kAttrSource);
}

void readDomain(const h5::Reader& r, Domain& d) {
    d.boxMin = attr3(r, sc::kAttrBoxMin);
    d.boxMax = attr3(r, sc::kAttrBoxMax);
    d.gravity = attr3(r, sc::kAttrGravity);
    const std::vector<std::int64_t> per = r.intAttr(sc::kAttrPeriodic, 3);
    for (int a = 0; a < 3; ++a) {
        if (per[a] != 0 && per[a] != 1) fail(r.file, r.attrObject(sc::kAttrPeriodic), "values must be 0 or 1");
        d.periodic[a] = per[a] == 1;
    }
}

void readParticles(const h5::Reader& r, Particles& p) {
    p.id = r.int64s(sc::kId);
    const std::size_t n = p.id.size();
    p.position = readVec3(r, sc::kPosition, n, sc::kId);
    p.radius = readScalars(r, sc::kRadius, n, sc::kId);
    p.velocity = readVec3(r, sc::kVelocity, n, sc::kId);
    p.angularVelocity = readVec3(r, sc::kAngularVelocity, n, sc::kId);
    const bool hasDensity = r.hasLink(sc::kDensity), hasMass = r.hasLink(sc::kMass);
    if (hasDensity && hasMass) fail(r.file, r.object(sc::kMass), "both density and mass given; store one");
    if (!hasDensity && !hasMass) fail(r.file, r.object(sc::kDensity), "missing dataset (nor is there mass)");
    if (hasDensity) p.density = readScalars(r, sc::kDensity, n, sc::kId);
    else p.mass = readScalars(r, sc::kMass, n, sc::kId);
    if (n == 0) { // nothing to tell apart: an empty snapshot keeps both empty
        p.density.clear();
        p.mass.clear();
    }
}

void readContacts(const h5::Reader& r, Contacts& c) {
    c.id1 = r.int64s(sc::kId1);
    const std::size_t m = c.id1.size();
    c.id2 = r.int64s(sc::kId2);
    if (c.id2.size() != m)
        fail(r.file, r.object(sc::kId2),
             std::to_string(c.id2.size()) + " rows, but " + r.object(sc::kId1) + " has " + std::to_string(m));
    c.point = readVec3(r, sc::kPoint, m, sc::kId1);
    c.normal = readVec3(r, sc::kNormal, m, sc::kId1);
    c.forceNormal = readVec3(r, sc::kForceNormal, m, sc::kId1);
    c.forceTangential = readVec3(r, sc::kForceTangential, m, sc::kId1);
    c.friction = readScalars(r, sc::kFriction, m, sc::kId1);
}

// /fluid/field: attributes first (they give the shape every dataset must have), then the datasets.
FluidField readField(const h5::Reader& fluid) {
    Handle g(H5Gopen2(fluid.loc, sc::kField, H5P_DEFAULT), H5Gclose);
    if (!g.valid()) fail(fluid.file, sc::kFieldPath, "cannot open as a group");
    const h5::Reader r{fluid.file, g.get(), sc::kFieldPath};
    FluidField f;
    f.origin = attr3(r, sc::kAttrOrigin);
    f.spacing = r.doubleAttr(sc::kAttrSpacing, 1)[0];
    const std::vector<std::int64_t> n = r.intAttr(sc::kAttrSize, 3);
    for (int a = 0; a < 3; ++a)
        if (n[a] < 1 || n[a] > kMaxFieldExtent)
            fail(r.file, r.attrObject(sc::kAttrSize),
                 "each of nx, ny, nz must be in [1, " + std::to_string(kMaxFieldExtent) + "], got " + std::to_string(n[a]));
    if (n[0] * n[1] > kMaxFieldCells / n[2])
        fail(r.file, r.attrObject(sc::kAttrSize), "more than " + std::to_string(kMaxFieldCells) + " cells");
    f.size = {n[0], n[1], n[2]};
    const std::vector<std::size_t> shape{std::size_t(n[0]), std::size_t(n[1]), std::size_t(n[2])};
    f.velocity = r.floats(sc::kFieldVelocity, {shape[0], shape[1], shape[2], 3});
    f.pressure = r.floats(sc::kFieldPressure, shape);
    f.solidFraction = r.floats(sc::kFieldSolidFraction, shape);
    return f;
}

Fluid readFluid(const h5::Reader& r) {
    Fluid f;
    std::size_t k = 0;
    f.profileZ = r.doubles(sc::kProfileZ, 0, k);
    f.pressure = readScalars(r, sc::kPressure, k, sc::kProfileZ);
    f.dischargeVelocity = readScalars(r, sc::kDischargeVelocity, k, sc::kProfileZ);
    f.rhoF = r.doubleAttr(sc::kAttrRhoF, 1)[0];
    f.nuF = r.doubleAttr(sc::kAttrNuF, 1)[0];
    f.inletPressure = r.doubleAttr(sc::kAttrInletPressure, 1)[0];
    f.outletPressure = r.doubleAttr(sc::kAttrOutletPressure, 1)[0];
    f.dx = r.doubleAttr(sc::kAttrDx, 1)[0];
    f.dt = r.doubleAttr(sc::kAttrDt, 1)[0];
    if (r.hasLink(sc::kField)) f.field = readField(r);
    return f;
}

const double* flat(const std::vector<Vec3>& v) { return v.empty() ? nullptr : v.front().data(); }

Handle createGroup(const std::string& file, hid_t f, const char* name) {
    Handle g(H5Gcreate2(f, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    if (!g.valid()) fail(file, name, "cannot create group");
    return g;
}

void writeField(const std::string& file, hid_t fluid, const FluidField& fd) {
    Handle g(H5Gcreate2(fluid, sc::kField, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    if (!g.valid()) fail(file, sc::kFieldPath, "cannot create group");
    const h5::Writer w{file, g.get(), sc::kFieldPath};
    w.doubleAttr(sc::kAttrOrigin, fd.origin.data(), 3, false);
    w.doubleAttr(sc::kAttrSpacing, &fd.spacing, 1, true);
    const int size[3] = {int(fd.size[0]), int(fd.size[1]), int(fd.size[2])};
    w.intAttr(sc::kAttrSize, size, 3, false);
    const std::vector<std::size_t> shape{std::size_t(fd.size[0]), std::size_t(fd.size[1]), std::size_t(fd.size[2])};
    w.floatsCompressed(sc::kFieldVelocity, fd.velocity.data(), {shape[0], shape[1], shape[2], 3});
    w.floatsCompressed(sc::kFieldPressure, fd.pressure.data(), shape);
    w.floatsCompressed(sc::kFieldSolidFraction, fd.solidFraction.data(), shape);
}

void writeAll(const std::string& file, hid_t f, const Snapshot& s) {
    const h5::Writer root{file, f, "/"};
    root.stringAttr(sc::kAttrFormat, sc::kFormat);
    const int version = sc::kVersion;
    root.intAttr(sc::kAttrVersion, &version, 1, true);
    root.doubleAttr(sc::kAttrTime, &s.time, 1, true);
    root.int64Attr(sc::kAttrStep, s.step);
    root.stringAttr(sc::kAttrSource, s.source);
    {
        Handle g = createGroup(file, f, sc::kDomain);
        const h5::Writer w{file, g.get(), sc::kDomain};
        w.doubleAttr(sc::kAttrBoxMin, s.domain.boxMin.data(), 3, false);
        w.doubleAttr(sc::kAttrBoxMax, s.domain.boxMax.data(), 3, false);
        w.doubleAttr(sc::kAttrGravity, s.domain.gravity.data(), 3, false);
        const int per[3] = {s.domain.periodic[0], s.domain.periodic[1], s.domain.periodic[2]};
        w.intAttr(sc::kAttrPeriodic, per, 3, false);
    }
    {
        const Particles& p = s.particles;
        Handle g = createGroup(file, f, sc::kParticles);
        const h5::Writer w{file, g.get(), sc::kParticles};
        const std::size_t n = p.size();
        w.int64s(sc::kId, p.id.data(), n);
        w.doubles(sc::kPosition, flat(p.position), n, 3);
        w.doubles(sc::kRadius, p.radius.data(), n, 0);
        w.doubles(sc::kVelocity, flat(p.velocity), n, 3);
        w.doubles(sc::kAngularVelocity, flat(p.angularVelocity), n, 3);
        if (!p.mass.empty()) w.doubles(sc::kMass, p.mass.data(), n, 0);
        else w.doubles(sc::kDensity, p.density.data(), n, 0);
    }
    {
        const Contacts& c = s.contacts;
        Handle g = createGroup(file, f, sc::kContacts);
        const h5::Writer w{file, g.get(), sc::kContacts};
        const std::size_t m = c.size();
        w.int64s(sc::kId1, c.id1.data(), m);
        w.int64s(sc::kId2, c.id2.data(), m);
        w.doubles(sc::kPoint, flat(c.point), m, 3);
        w.doubles(sc::kNormal, flat(c.normal), m, 3);
        w.doubles(sc::kForceNormal, flat(c.forceNormal), m, 3);
        w.doubles(sc::kForceTangential, flat(c.forceTangential), m, 3);
        w.doubles(sc::kFriction, c.friction.data(), m, 0);
    }
    if (s.fluid) {
        const Fluid& fl = *s.fluid;
        Handle g = createGroup(file, f, sc::kFluid);
        const h5::Writer w{file, g.get(), sc::kFluid};
        const std::size_t k = fl.profileZ.size();
        w.doubles(sc::kProfileZ, fl.profileZ.data(), k, 0);
        w.doubles(sc::kPressure, fl.pressure.data(), k, 0);
        w.doubles(sc::kDischargeVelocity, fl.dischargeVelocity.data(), k, 0);
        w.doubleAttr(sc::kAttrRhoF, &fl.rhoF, 1, true);
        w.doubleAttr(sc::kAttrNuF, &fl.nuF, 1, true);
        w.doubleAttr(sc::kAttrInletPressure, &fl.inletPressure, 1, true);
        w.doubleAttr(sc::kAttrOutletPressure, &fl.outletPressure, 1, true);
        w.doubleAttr(sc::kAttrDx, &fl.dx, 1, true);
        w.doubleAttr(sc::kAttrDt, &fl.dt, 1, true);
        if (fl.field) writeField(file, g.get(), *fl.field);
    }
}

//! Removes the temporary file on scope exit unless released.
class TempFile {
public:
    explicit TempFile(std::string path) : path_(std::move(path)) {}
    ~TempFile() {
        if (!path_.empty()) std::remove(path_.c_str());
    }
    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;
    void release() { path_.clear(); }

private:
    std::string path_;
};

} // namespace

Snapshot readSnapshot(const std::string& path) {
    const h5::ErrorSilencer quiet;
    checkSignature(path);
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    if (!fapl.valid() || H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG) < 0)
        fail(path, "/", "cannot set up HDF5 file access");
    Handle f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get()), H5Fclose);
    if (!f.valid()) fail(path, "/", "HDF5 cannot open the file (truncated or corrupted?)");

    Snapshot s;
    readRoot(h5::Reader{path, f.get(), "/"}, s);
    {
        Handle g = openGroup(path, f.get(), sc::kDomain, true);
        readDomain(h5::Reader{path, g.get(), sc::kDomain}, s.domain);
    }
    {
        Handle g = openGroup(path, f.get(), sc::kParticles, true);
        readParticles(h5::Reader{path, g.get(), sc::kParticles}, s.particles);
    }
    {
        Handle g = openGroup(path, f.get(), sc::kContacts, true);
        readContacts(h5::Reader{path, g.get(), sc::kContacts}, s.contacts);
    }
    if (Handle g = openGroup(path, f.get(), sc::kFluid, false); g.valid())
        s.fluid = readFluid(h5::Reader{path, g.get(), sc::kFluid});
    validate(s, path);
    return s;
}

void writeSnapshot(const std::string& path, const Snapshot& snap) {
    validate(snap, path);
    const h5::ErrorSilencer quiet;
    const std::string tmp = path + ".tmp." + std::to_string(static_cast<long>(getpid()));
    TempFile guard(tmp);
    {
        // File format of HDF5 1.8 (readable by HDF5 >= 1.8): its superblock and object headers
        // carry checksums, so a corrupted file is refused by HDF5 before it decodes the damaged
        // header (HDF5 1.10.8 crashes decoding some corrupted v1 attribute messages).
        Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
        if (!fapl.valid() || H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_V18) < 0)
            fail(path, "/", "cannot set up HDF5 file access");
        Handle f(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose);
        if (!f.valid()) fail(path, "/", "cannot create the temporary file " + tmp);
        writeAll(path, f.get(), snap);
        if (H5Fflush(f.get(), H5F_SCOPE_GLOBAL) < 0 || f.close() < 0) fail(path, "/", "cannot flush/close " + tmp);
    }
    const int fd = ::open(tmp.c_str(), O_RDONLY);
    if (fd < 0 || ::fsync(fd) != 0) {
        const std::string err = std::strerror(errno);
        if (fd >= 0) ::close(fd);
        fail(path, "/", "cannot sync " + tmp + ": " + err);
    }
    ::close(fd);
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
        fail(path, "/", "cannot rename " + tmp + " to it: " + std::strerror(errno));
    guard.release();
}

} // namespace snapshot
