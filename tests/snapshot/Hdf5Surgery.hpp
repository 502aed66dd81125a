// SPDX-License-Identifier: MIT
/*! \file Hdf5Surgery.hpp
    \brief Test helper: edits a valid snapshot file in place with the HDF5 C API (remove or replace
    datasets and attributes, change values) to make the broken files the readers must refuse. */
#pragma once

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "snapshot/SnapshotIO.hpp"

namespace testutil {

//! Opens a file read-write for surgery; closes it (and checks) on destruction.
class Surgery {
public:
    explicit Surgery(const std::string& path) : f_(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT)) {
        EXPECT_GE(f_, 0);
    }
    ~Surgery() { EXPECT_GE(H5Fclose(f_), 0); }
    Surgery(const Surgery&) = delete;
    Surgery& operator=(const Surgery&) = delete;

    void remove(const char* path) { EXPECT_GE(H5Ldelete(f_, path, H5P_DEFAULT), 0); }

    //! Replaces (or creates) dataset PATH with the given type, shape and data (nullptr: zeros).
    void replace(const char* path, hid_t type, std::vector<hsize_t> dims, const void* data = nullptr) {
        if (H5Lexists(f_, path, H5P_DEFAULT) > 0) remove(path);
        const hid_t s = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
        const hid_t d = H5Dcreate2(f_, path, type, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        EXPECT_GE(d, 0);
        hsize_t n = 1;
        for (hsize_t x : dims) n *= x;
        std::vector<char> zeros(n * H5Tget_size(type), 0);
        EXPECT_GE(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data ? data : zeros.data()), 0);
        H5Dclose(d);
        H5Sclose(s);
    }

    //! Reads a whole double dataset, lets \p edit change it, writes it back.
    template <class F>
    void editDoubles(const char* path, F edit) { editAs<double>(path, H5T_NATIVE_DOUBLE, edit); }
    template <class F>
    void editInt64s(const char* path, F edit) { editAs<std::int64_t>(path, H5T_NATIVE_INT64, edit); }
    template <class F>
    void editFloats(const char* path, F edit) { editAs<float>(path, H5T_NATIVE_FLOAT, edit); }

    //! Replaces attribute NAME of object OBJ by an int attribute of COUNT values (0 = scalar).
    void intAttr(const char* obj, const char* name, std::vector<int> values, bool scalar) {
        EXPECT_GE(H5Adelete_by_name(f_, obj, name, H5P_DEFAULT), 0);
        const hsize_t n = values.size();
        const hid_t s = scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr);
        const hid_t a = H5Acreate_by_name(f_, obj, name, H5T_NATIVE_INT, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        EXPECT_GE(a, 0);
        EXPECT_GE(H5Awrite(a, H5T_NATIVE_INT, values.data()), 0);
        H5Aclose(a);
        H5Sclose(s);
    }

    //! Replaces a string attribute, fixed-length (no NUL) or variable-length (as h5py writes).
    void stringAttr(const char* obj, const char* name, const std::string& value, bool variable = false) {
        EXPECT_GE(H5Adelete_by_name(f_, obj, name, H5P_DEFAULT), 0);
        const hid_t t = H5Tcopy(H5T_C_S1);
        H5Tset_size(t, variable ? H5T_VARIABLE : value.size());
        if (variable) H5Tset_cset(t, H5T_CSET_UTF8);
        const hid_t s = H5Screate(H5S_SCALAR);
        const hid_t a = H5Acreate_by_name(f_, obj, name, t, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        const char* p = value.c_str();
        EXPECT_GE(H5Awrite(a, t, variable ? static_cast<const void*>(&p) : value.data()), 0);
        H5Aclose(a);
        H5Sclose(s);
        H5Tclose(t);
    }

    void removeAttr(const char* obj, const char* name) { EXPECT_GE(H5Adelete_by_name(f_, obj, name, H5P_DEFAULT), 0); }


private:
    //! Reads dataset \p path as \p type (values T), lets \p edit change them, writes them back.
    template <class T, class F>
    void editAs(const char* path, hid_t type, F edit) {
        const hid_t d = H5Dopen2(f_, path, H5P_DEFAULT);
        const hid_t s = H5Dget_space(d);
        std::vector<T> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
        EXPECT_GE(H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0);
        edit(v);
        EXPECT_GE(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0);
        H5Sclose(s);
        H5Dclose(d);
    }

    hid_t f_;
};

//! readSnapshot(\p path) must throw SnapshotError whose message names the file, \p object and \p what.
inline void expectReadError(const std::string& path, const std::string& object, const std::string& what) {
    try {
        snapshot::readSnapshot(path);
        ADD_FAILURE() << "no error; expected " << object << ": " << what;
    } catch (const snapshot::SnapshotError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find(path), std::string::npos) << m;
        EXPECT_NE(m.find(object), std::string::npos) << m << "\n  (expected the object " << object << ")";
        EXPECT_NE(m.find(what), std::string::npos) << m << "\n  (expected " << what << ")";
    }
}

//! Copies \p path truncated to each of \p lengths bytes (to \p copyOf(n)) and expects readSnapshot
//! to throw SnapshotError naming the copy (the reader contract: never crash on a malformed file).
template <class Name>
void expectTruncatedCopiesRefused(const std::string& path, const std::vector<std::uintmax_t>& lengths, Name copyOf) {
    const auto size = std::filesystem::file_size(path);
    for (const std::uintmax_t n : lengths) {
        const std::string cut = copyOf(n);
        std::filesystem::copy_file(path, cut);
        std::filesystem::resize_file(cut, n);
        try {
            snapshot::readSnapshot(cut);
            ADD_FAILURE() << "no error for a copy truncated to " << n << " of " << size << " bytes";
        } catch (const snapshot::SnapshotError& e) {
            EXPECT_NE(std::string(e.what()).find(cut), std::string::npos) << e.what();
        }
    }
}

} // namespace testutil
