// SPDX-License-Identifier: MIT
/*! \file Hdf5.hpp
    \brief Internal to the snapshot target: RAII handles over the HDF5 C API and checked
    read/write helpers. Every failure throws SnapshotError("FILE: OBJECT: what"). */
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

#include "snapshot/Snapshot.hpp"

namespace snapshot::h5 {

//! Owns one HDF5 identifier and closes it with the matching H5?close on destruction.
class Handle {
public:
    using Closer = herr_t (*)(hid_t);
    Handle() = default;
    Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Handle(Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = H5I_INVALID_HID; }
    Handle& operator=(Handle&& o) noexcept;
    ~Handle() { close(); }

    hid_t get() const { return id_; }       //!< the identifier (negative when invalid)
    bool valid() const { return id_ >= 0; } //!< true when the call that made it succeeded
    //! Closes now; returns the H5?close status (0 when there was nothing to close).
    herr_t close();

private:
    hid_t id_ = H5I_INVALID_HID;
    Closer closer_ = nullptr;
};

//! Turns off HDF5's automatic error-stack printing for its lifetime, then restores it.
class ErrorSilencer {
public:
    ErrorSilencer();
    ~ErrorSilencer();
    ErrorSilencer(const ErrorSilencer&) = delete;
    ErrorSilencer& operator=(const ErrorSilencer&) = delete;

private:
    H5E_auto2_t func_ = nullptr;
    void* data_ = nullptr;
};

//! Throws SnapshotError("FILE: OBJECT: WHAT").
[[noreturn]] void fail(const std::string& file, const std::string& object, const std::string& what);

//! Reading context: the file being read (for messages) and the open location.
struct Reader {
    std::string file; //!< path shown in messages
    hid_t loc;        //!< open file or group
    std::string path; //!< HDF5 path of loc ("/", "/particles", ...)

    std::string object(const char* name) const; //!< full HDF5 path of a child
    std::string attrObject(const char* name) const; //!< "attribute NAME of PATH"
    bool hasLink(const char* name) const;        //!< child link exists
    bool hasAttr(const char* name) const;        //!< attribute exists

    //! Dataset of \p cols columns ((N) when cols == 0, (N, cols) otherwise) of floats, read as
    //! native double; \p rows receives N.
    std::vector<double> doubles(const char* name, int cols, std::size_t& rows) const;
    //! (N,3) dataset of floats read as native double straight into (x, y, z) rows (no staging copy);
    //! \p rows receives N.
    std::vector<Vec3> vec3s(const char* name, std::size_t& rows) const;
    //! (N) dataset of integers, read as int64.
    std::vector<std::int64_t> int64s(const char* name) const;
    //! Float dataset of exactly \p shape (any rank), read as native float, row-major.
    std::vector<float> floats(const char* name, const std::vector<std::size_t>& shape) const;

    std::vector<double> doubleAttr(const char* name, std::size_t count) const; //!< scalar (count 1) or (count)
    std::vector<std::int64_t> intAttr(const char* name, std::size_t count) const; //!< integer class
    std::string stringAttr(const char* name) const; //!< scalar, fixed or variable length
};

//! Writing context: the open location; failures name \p file and the object.
struct Writer {
    std::string file;
    hid_t loc;
    std::string path;

    void doubles(const char* name, const double* data, std::size_t rows, int cols) const;
    void int64s(const char* name, const std::int64_t* data, std::size_t rows) const;
    //! float32 dataset of \p shape (row-major \p data), chunked, shuffled and deflate-compressed.
    void floatsCompressed(const char* name, const float* data, const std::vector<std::size_t>& shape) const;
    void doubleAttr(const char* name, const double* data, std::size_t count, bool scalar) const;
    void intAttr(const char* name, const int* data, std::size_t count, bool scalar) const;
    void int64Attr(const char* name, std::int64_t value) const;
    void stringAttr(const char* name, const std::string& value) const;
};

} // namespace snapshot::h5
