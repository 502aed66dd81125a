// SPDX-License-Identifier: MIT
/*! \file VtkXml.hpp
    \brief Minimal writer of VTK XML files (UnstructuredGrid .vtu, ImageData .vti, Collection .pvd) that
    VTK's and ParaView's stock readers open: version 1.0, little-endian, UInt64 headers, every
    DataArray inline in base64 ("binary" format, uncompressed: one base64 stream of header + data).
    No dependence on the snapshot or the metrics. */
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <string>
#include <vector>

namespace analysis::vtk {

//! VTK XML type names of the element types used here.
enum class Type { UInt8, Int32, Int64, Float32, Float64 };

//! One named DataArray: raw little-endian values, tuples x components of them.
struct DataArray {
    std::string name;
    Type type = Type::Float64;
    int components = 1;
    std::size_t tuples = 0;
    std::vector<unsigned char> bytes;
};

namespace detail {
template <class T> constexpr Type typeOf();
template <> constexpr Type typeOf<std::uint8_t>() { return Type::UInt8; }
template <> constexpr Type typeOf<std::int32_t>() { return Type::Int32; }
template <> constexpr Type typeOf<std::int64_t>() { return Type::Int64; }
template <> constexpr Type typeOf<float>() { return Type::Float32; }
template <> constexpr Type typeOf<double>() { return Type::Float64; }
} // namespace detail

//! A DataArray holding \p values (tuples x \p components, tuple-major). The host must be little-endian
//! (checked at compile time in VtkXml.cpp).
template <class T>
DataArray makeArray(const std::string& name, const std::vector<T>& values, int components = 1) {
    DataArray a;
    a.name = name;
    a.type = detail::typeOf<T>();
    a.components = components;
    a.tuples = values.size() / static_cast<std::size_t>(components);
    a.bytes.resize(values.size() * sizeof(T));
    if (!values.empty()) std::memcpy(a.bytes.data(), values.data(), a.bytes.size());
    return a;
}

//! Points, cells (VTK connectivity/offsets/types arrays) and their data.
struct UnstructuredGrid {
    std::vector<double> points;               //!< 3 per point [m]
    std::vector<std::int64_t> connectivity;   //!< point indices of every cell, concatenated
    std::vector<std::int64_t> offsets;        //!< end of each cell in connectivity
    std::vector<std::uint8_t> types;          //!< VTK cell type per cell (kVertex, kLine)
    std::vector<DataArray> pointData, cellData;

    static constexpr std::uint8_t kVertex = 1; //!< VTK_VERTEX
    static constexpr std::uint8_t kLine = 3;   //!< VTK_LINE
    std::size_t numPoints() const { return points.size() / 3; }
    std::size_t numCells() const { return types.size(); }
};

//! A regular grid of nx x ny x nz points; point (i, j, k) at origin + spacing * (i, j, k). Point data
//! are ordered x fastest (VTK's order).
struct ImageData {
    std::array<std::int64_t, 3> size{1, 1, 1};
    std::array<double, 3> origin{0, 0, 0};
    std::array<double, 3> spacing{1, 1, 1};
    std::vector<DataArray> pointData;
};

//! One dataset of a .pvd collection: its time, its part (block) number and its file (relative path).
struct CollectionEntry {
    double time = 0.0;
    int part = 0;
    std::string file;
};

//! Base64 (RFC 4648, with padding) of \p n bytes.
std::string base64(const unsigned char* data, std::size_t n);
//! \p text with &, <, >, " escaped for an XML attribute value.
std::string xmlEscape(const std::string& text);

//! Writes a .vtu. Throws std::invalid_argument when an array's tuple count does not match the points
//! or cells, or the cell arrays are inconsistent.
void writeUnstructuredGrid(std::ostream& os, const UnstructuredGrid& grid);
//! Writes a .vti. Throws std::invalid_argument when an array's tuple count is not nx ny nz.
void writeImageData(std::ostream& os, const ImageData& image);
//! Writes a .pvd (VTKFile type "Collection").
void writeCollection(std::ostream& os, const std::vector<CollectionEntry>& entries);

} // namespace analysis::vtk
