// SPDX-License-Identifier: MIT
#include "snapshot/Hdf5.hpp"

#include <cstdint>
#include <limits>

#include "snapshot/HugePages.hpp"

#include "snapshot/SnapshotIO.hpp"

namespace snapshot::h5 {

namespace {

// Largest ratio of logical to stored bytes we accept (deflate cannot exceed ~1032:1), plus a
// fixed allowance. Bounds the memory a corrupted or hostile header can make us allocate.
constexpr hsize_t kMaxExpansion = 1100;
constexpr hsize_t kExpansionSlack = 1 << 16;
constexpr std::size_t kMaxStringAttr = 1 << 20;

const char* className(H5T_class_t c) {
    switch (c) {
    case H5T_INTEGER: return "integer";
    case H5T_FLOAT: return "float";
    case H5T_STRING: return "string";
    default: return "non-numeric";
    }
}

// Shape of a dataspace as a list of dims; fails for null dataspaces and bad calls.
std::vector<hsize_t> shapeOf(hid_t space, const std::string& file, const std::string& obj) {
    const H5S_class_t cls = H5Sget_simple_extent_type(space);
    if (cls == H5S_SCALAR) return {};
    if (cls != H5S_SIMPLE) fail(file, obj, "has an empty (null) or unreadable dataspace");
    const int rank = H5Sget_simple_extent_ndims(space);
    if (rank < 0 || rank > H5S_MAX_RANK) fail(file, obj, "has an unreadable dataspace");
    std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
    if (rank > 0 && H5Sget_simple_extent_dims(space, dims.data(), nullptr) < 0)
        fail(file, obj, "has an unreadable dataspace");
    return dims;
}

std::string shapeText(const std::vector<hsize_t>& dims) {
    if (dims.empty()) return "scalar";
    std::string s = "(";
    for (std::size_t i = 0; i < dims.size(); ++i) s += (i ? "," : "") + std::to_string(dims[i]);
    return s + ")";
}

// Refuses a dataset whose stored bytes are implausibly few for \p bytes of logical data (a corrupted
// header must not make us allocate more than kMaxExpansion times what the file holds).
void checkStorage(hid_t d, const std::string& file, const std::string& obj, hsize_t bytes,
                  const std::vector<hsize_t>& dims) {
    if (bytes == 0) return;
    const hsize_t stored = H5Dget_storage_size(d);
    if (stored == 0) fail(file, obj, "no data stored");
    if (bytes > stored * kMaxExpansion + kExpansionSlack)
        fail(file, obj, "stored size (" + std::to_string(stored) + " bytes) too small for shape " + shapeText(dims) +
                            " (corrupted file?)");
}

// Opens dataset NAME, checks its type class (integers of at most 64 bits) and returns its shape in \p dims.
Handle openTyped(const Reader& r, const char* name, H5T_class_t cls, std::vector<hsize_t>& dims) {
    const std::string obj = r.object(name);
    if (!r.hasLink(name)) fail(r.file, obj, "missing dataset");
    Handle d(H5Dopen2(r.loc, name, H5P_DEFAULT), H5Dclose);
    if (!d.valid()) fail(r.file, obj, "cannot open as a dataset");
    Handle t(H5Dget_type(d.get()), H5Tclose);
    if (!t.valid()) fail(r.file, obj, "unreadable datatype");
    const H5T_class_t got = H5Tget_class(t.get());
    if (got != cls)
        fail(r.file, obj, std::string("wrong type: expected ") + className(cls) + ", found " + className(got));
    if (cls == H5T_INTEGER && H5Tget_size(t.get()) > 8) fail(r.file, obj, "wrong type: integer wider than 64 bits");
    Handle s(H5Dget_space(d.get()), H5Sclose);
    if (!s.valid()) fail(r.file, obj, "unreadable dataspace");
    dims = shapeOf(s.get(), r.file, obj);
    return d;
}

// Opens dataset NAME and checks its type class, rank and column count; returns the row count.
Handle openArray(const Reader& r, const char* name, H5T_class_t cls, int cols, std::size_t& rows) {
    const std::string obj = r.object(name);
    std::vector<hsize_t> dims;
    Handle d = openTyped(r, name, cls, dims);
    const std::string expected = cols == 0 ? "(N)" : "(N," + std::to_string(cols) + ")";
    const bool ok = cols == 0 ? dims.size() == 1 : dims.size() == 2 && dims[1] == static_cast<hsize_t>(cols);
    if (!ok) fail(r.file, obj, "wrong shape: expected " + expected + ", found " + shapeText(dims));
    const hsize_t width = cols == 0 ? 1 : static_cast<hsize_t>(cols);
    if (dims[0] > std::numeric_limits<std::size_t>::max() / (8 * width)) fail(r.file, obj, "too many rows");
    checkStorage(d.get(), r.file, obj, dims[0] * width * 8, dims);
    rows = static_cast<std::size_t>(dims[0]);
    return d;
}

// Opens float dataset NAME and checks that its shape is exactly \p expected.
Handle openFloatShape(const Reader& r, const char* name, const std::vector<hsize_t>& expected) {
    const std::string obj = r.object(name);
    std::vector<hsize_t> dims;
    Handle d = openTyped(r, name, H5T_FLOAT, dims);
    if (dims != expected)
        fail(r.file, obj, "wrong shape: expected " + shapeText(expected) + ", found " + shapeText(dims));
    hsize_t count = 1;
    for (const hsize_t n : dims) {
        if (n != 0 && count > std::numeric_limits<std::size_t>::max() / (4 * n)) fail(r.file, obj, "too many values");
        count *= n;
    }
    checkStorage(d.get(), r.file, obj, count * 4, dims);
    return d;
}

// Opens attribute NAME, checks class and that it holds exactly COUNT elements.
Handle openAttr(const Reader& r, const char* name, H5T_class_t cls, std::size_t count) {
    const std::string obj = r.attrObject(name);
    if (!r.hasAttr(name)) fail(r.file, obj, "missing attribute");
    Handle a(H5Aopen(r.loc, name, H5P_DEFAULT), H5Aclose);
    if (!a.valid()) fail(r.file, obj, "cannot open attribute");
    Handle t(H5Aget_type(a.get()), H5Tclose);
    if (!t.valid()) fail(r.file, obj, "unreadable datatype");
    const H5T_class_t got = H5Tget_class(t.get());
    if (got != cls)
        fail(r.file, obj, std::string("wrong type: expected ") + className(cls) + ", found " + className(got));
    Handle s(H5Aget_space(a.get()), H5Sclose);
    if (!s.valid()) fail(r.file, obj, "unreadable dataspace");
    const std::vector<hsize_t> dims = shapeOf(s.get(), r.file, obj);
    const bool ok = dims.empty() ? count == 1 : dims.size() == 1 && dims[0] == count;
    if (!ok)
        fail(r.file, obj,
             "wrong shape: expected " + std::string(count == 1 ? "scalar" : "(" + std::to_string(count) + ")") +
                 ", found " + shapeText(dims));
    return a;
}

void check(herr_t status, const std::string& file, const std::string& obj, const char* what) {
    if (status < 0) fail(file, obj, what);
}

//! A vector of \p n value-initialised elements on huge pages (HugePages.hpp): a 100 MB array then
//! costs ~50 page faults instead of ~25,000.
template <class T>
std::vector<T> freshVector(std::size_t n) {
    std::vector<T> v;
    reserveHuge(v, n);
    v.resize(n);
    return v;
}

//! Reads all of dataset \p d as \p memType into \p dst. For the writer's layout (contiguous, native
//! types) HDF5 copies straight from the file into \p dst; measured on the 452 MB bench snapshot, a
//! pread(2) of the raw data by its offset, on one or two threads, was no faster.
void readAll(const Reader& r, hid_t d, hid_t memType, void* dst, const std::string& obj) {
    check(H5Dread(d, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, dst), r.file, obj, "cannot read data (corrupted file?)");
}

} // namespace

Handle& Handle::operator=(Handle&& o) noexcept {
    if (this != &o) {
        close();
        id_ = o.id_;
        closer_ = o.closer_;
        o.id_ = H5I_INVALID_HID;
    }
    return *this;
}

herr_t Handle::close() {
    herr_t status = 0;
    if (id_ >= 0 && closer_) status = closer_(id_);
    id_ = H5I_INVALID_HID;
    return status;
}

ErrorSilencer::ErrorSilencer() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

ErrorSilencer::~ErrorSilencer() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

void fail(const std::string& file, const std::string& object, const std::string& what) {
    throw SnapshotError(file + ": " + object + ": " + what);
}

std::string Reader::object(const char* name) const {
    return path == "/" ? "/" + std::string(name) : path + "/" + name;
}

std::string Reader::attrObject(const char* name) const { return "attribute " + std::string(name) + " of " + path; }

bool Reader::hasLink(const char* name) const { return H5Lexists(loc, name, H5P_DEFAULT) > 0; }

bool Reader::hasAttr(const char* name) const { return H5Aexists(loc, name) > 0; }

std::vector<double> Reader::doubles(const char* name, int cols, std::size_t& rows) const {
    Handle d = openArray(*this, name, H5T_FLOAT, cols, rows);
    std::vector<double> out = freshVector<double>(rows * static_cast<std::size_t>(cols == 0 ? 1 : cols));
    if (!out.empty()) readAll(*this, d.get(), H5T_NATIVE_DOUBLE, out.data(), object(name));
    return out;
}

std::vector<Vec3> Reader::vec3s(const char* name, std::size_t& rows) const {
    static_assert(sizeof(Vec3) == 3 * sizeof(double), "a Vec3 row is three contiguous doubles");
    Handle d = openArray(*this, name, H5T_FLOAT, 3, rows);
    std::vector<Vec3> out = freshVector<Vec3>(rows);
    if (!out.empty()) readAll(*this, d.get(), H5T_NATIVE_DOUBLE, out.data(), object(name));
    return out;
}

std::vector<std::int64_t> Reader::int64s(const char* name) const {
    std::size_t rows = 0;
    Handle d = openArray(*this, name, H5T_INTEGER, 0, rows);
    std::vector<std::int64_t> out = freshVector<std::int64_t>(rows);
    if (!out.empty())
        readAll(*this, d.get(), H5T_NATIVE_INT64, out.data(), object(name));
    return out;
}

std::vector<float> Reader::floats(const char* name, const std::vector<std::size_t>& shape) const {
    const std::vector<hsize_t> expected(shape.begin(), shape.end());
    Handle d = openFloatShape(*this, name, expected);
    std::size_t count = 1;
    for (const std::size_t n : shape) count *= n;
    std::vector<float> out(count);
    if (!out.empty())
        check(H5Dread(d.get(), H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), file, object(name),
              "cannot read data (corrupted file?)");
    return out;
}

std::vector<double> Reader::doubleAttr(const char* name, std::size_t count) const {
    Handle a = openAttr(*this, name, H5T_FLOAT, count);
    std::vector<double> out(count);
    check(H5Aread(a.get(), H5T_NATIVE_DOUBLE, out.data()), file, attrObject(name), "cannot read attribute");
    return out;
}

std::vector<std::int64_t> Reader::intAttr(const char* name, std::size_t count) const {
    Handle a = openAttr(*this, name, H5T_INTEGER, count);
    std::vector<std::int64_t> out(count);
    check(H5Aread(a.get(), H5T_NATIVE_INT64, out.data()), file, attrObject(name), "cannot read attribute");
    return out;
}

std::string Reader::stringAttr(const char* name) const {
    const std::string obj = attrObject(name);
    Handle a = openAttr(*this, name, H5T_STRING, 1);
    Handle ft(H5Aget_type(a.get()), H5Tclose);
    if (!ft.valid()) fail(file, obj, "unreadable datatype");
    Handle mt(H5Tcopy(H5T_C_S1), H5Tclose);
    if (!mt.valid()) fail(file, obj, "cannot build a string type");
    const H5T_cset_t cset = H5Tget_cset(ft.get());
    if (cset < 0 || H5Tset_cset(mt.get(), cset) < 0) fail(file, obj, "unreadable character set");
    const htri_t variable = H5Tis_variable_str(ft.get());
    if (variable < 0) fail(file, obj, "unreadable datatype");
    if (variable > 0) {
        check(H5Tset_size(mt.get(), H5T_VARIABLE), file, obj, "cannot build a string type");
        char* p = nullptr;
        check(H5Aread(a.get(), mt.get(), &p), file, obj, "cannot read attribute");
        std::string out = p ? std::string(p) : std::string();
        H5free_memory(p);
        return out;
    }
    const std::size_t size = H5Tget_size(ft.get());
    if (size == 0 || size > kMaxStringAttr) fail(file, obj, "string attribute of unreasonable size");
    Handle fixed(H5Tcopy(ft.get()), H5Tclose); // same size and padding as stored: no conversion
    if (!fixed.valid()) fail(file, obj, "cannot build a string type");
    std::vector<char> buf(size + 1, '\0');
    check(H5Aread(a.get(), fixed.get(), buf.data()), file, obj, "cannot read attribute");
    return std::string(buf.data());
}

void Writer::doubles(const char* name, const double* data, std::size_t rows, int cols) const {
    const std::string obj = (path == "/" ? "/" : path + "/") + name;
    const hsize_t dims[2] = {rows, static_cast<hsize_t>(cols)};
    Handle s(H5Screate_simple(cols == 0 ? 1 : 2, dims, nullptr), H5Sclose);
    if (!s.valid()) fail(file, obj, "cannot create dataspace");
    Handle d(H5Dcreate2(loc, name, H5T_NATIVE_DOUBLE, s.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
    if (!d.valid()) fail(file, obj, "cannot create dataset");
    if (rows > 0)
        check(H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), file, obj, "cannot write");
    check(d.close(), file, obj, "cannot close dataset");
}

void Writer::int64s(const char* name, const std::int64_t* data, std::size_t rows) const {
    const std::string obj = (path == "/" ? "/" : path + "/") + name;
    const hsize_t dims[1] = {rows};
    Handle s(H5Screate_simple(1, dims, nullptr), H5Sclose);
    if (!s.valid()) fail(file, obj, "cannot create dataspace");
    Handle d(H5Dcreate2(loc, name, H5T_NATIVE_INT64, s.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
    if (!d.valid()) fail(file, obj, "cannot create dataset");
    if (rows > 0)
        check(H5Dwrite(d.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), file, obj, "cannot write");
    check(d.close(), file, obj, "cannot close dataset");
}

void Writer::floatsCompressed(const char* name, const float* data, const std::vector<std::size_t>& shape) const {
    const std::string obj = (path == "/" ? "/" : path + "/") + name;
    const std::vector<hsize_t> dims(shape.begin(), shape.end());
    hsize_t count = 1;
    for (const hsize_t n : dims) count *= n;
    if (dims.empty() || count == 0) fail(file, obj, "cannot write an empty compressed field");
    // chunks of at most 2^18 values (1 MiB): halve the leading dimensions until the chunk fits
    std::vector<hsize_t> chunk = dims;
    for (std::size_t a = 0; a < chunk.size(); ++a) {
        hsize_t total = 1;
        for (const hsize_t n : chunk) total *= n;
        while (total > (hsize_t{1} << 18) && chunk[a] > 1) {
            total = total / chunk[a] * ((chunk[a] + 1) / 2);
            chunk[a] = (chunk[a] + 1) / 2;
        }
    }
    if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) <= 0) fail(file, obj, "this HDF5 library has no deflate filter");
    Handle s(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
    if (!s.valid()) fail(file, obj, "cannot create dataspace");
    Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    if (!dcpl.valid() || H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data()) < 0 ||
        H5Pset_shuffle(dcpl.get()) < 0 || H5Pset_deflate(dcpl.get(), 4) < 0)
        fail(file, obj, "cannot set up chunked deflate compression");
    Handle d(H5Dcreate2(loc, name, H5T_NATIVE_FLOAT, s.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), H5Dclose);
    if (!d.valid()) fail(file, obj, "cannot create dataset");
    check(H5Dwrite(d.get(), H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), file, obj, "cannot write");
    check(d.close(), file, obj, "cannot close dataset");
}

namespace {

void writeAttr(const Writer& w, const char* name, hid_t type, const void* data, std::size_t count, bool scalar) {
    const std::string obj = "attribute " + std::string(name) + " of " + w.path;
    const hsize_t dims[1] = {count};
    Handle s(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, dims, nullptr), H5Sclose);
    if (!s.valid()) fail(w.file, obj, "cannot create dataspace");
    Handle a(H5Acreate2(w.loc, name, type, s.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (!a.valid()) fail(w.file, obj, "cannot create attribute");
    check(H5Awrite(a.get(), type, data), w.file, obj, "cannot write attribute");
    check(a.close(), w.file, obj, "cannot close attribute");
}

} // namespace

void Writer::doubleAttr(const char* name, const double* data, std::size_t count, bool scalar) const {
    writeAttr(*this, name, H5T_NATIVE_DOUBLE, data, count, scalar);
}

void Writer::intAttr(const char* name, const int* data, std::size_t count, bool scalar) const {
    writeAttr(*this, name, H5T_NATIVE_INT, data, count, scalar);
}

void Writer::int64Attr(const char* name, std::int64_t value) const {
    writeAttr(*this, name, H5T_NATIVE_INT64, &value, 1, true);
}

void Writer::stringAttr(const char* name, const std::string& value) const {
    // Fixed-length (value + NUL), UTF-8: stored inline in the attribute. Variable-length strings
    // live in the global heap, whose reader in HDF5 1.10.8 can loop forever on a corrupted file.
    const std::string obj = "attribute " + std::string(name) + " of " + path;
    Handle t(H5Tcopy(H5T_C_S1), H5Tclose);
    if (!t.valid() || H5Tset_size(t.get(), value.size() + 1) < 0 || H5Tset_strpad(t.get(), H5T_STR_NULLTERM) < 0 ||
        H5Tset_cset(t.get(), H5T_CSET_UTF8) < 0)
        fail(file, obj, "cannot build a string type");
    writeAttr(*this, name, t.get(), value.c_str(), 1, true);
}

} // namespace snapshot::h5
