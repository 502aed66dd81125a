// SPDX-License-Identifier: MIT
#include "export/VtkXml.hpp"

#include <cstdio>
#include <stdexcept>

namespace analysis::vtk {

namespace {

#if !defined(__BYTE_ORDER__) || __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "VtkXml writes the host's bytes and declares them LittleEndian"
#endif

const char* typeName(Type t) {
    switch (t) {
    case Type::UInt8: return "UInt8";
    case Type::Int32: return "Int32";
    case Type::Int64: return "Int64";
    case Type::Float32: return "Float32";
    default: return "Float64";
    }
}

// One inline binary DataArray: base64 of (UInt64 byte count, then the bytes), as one stream.
void writeArray(std::ostream& os, const DataArray& a, const char* indent) {
    std::vector<unsigned char> buf(8 + a.bytes.size());
    const std::uint64_t n = a.bytes.size();
    std::memcpy(buf.data(), &n, 8);
    if (!a.bytes.empty()) std::memcpy(buf.data() + 8, a.bytes.data(), a.bytes.size());
    os << indent << "<DataArray type=\"" << typeName(a.type) << "\" Name=\"" << xmlEscape(a.name) << '"';
    if (a.components != 1) os << " NumberOfComponents=\"" << a.components << '"';
    os << " format=\"binary\">\n" << indent << "  " << base64(buf.data(), buf.size()) << '\n' << indent << "</DataArray>\n";
}

std::size_t sizeOf(Type t) {
    switch (t) {
    case Type::UInt8: return 1;
    case Type::Int32:
    case Type::Float32: return 4;
    default: return 8;
    }
}

void checkTuples(const std::vector<DataArray>& arrays, std::size_t n, const char* what) {
    for (const auto& a : arrays) {
        if (a.tuples != n)
            throw std::invalid_argument(std::string("vtk: ") + what + " array '" + a.name + "' has " +
                                        std::to_string(a.tuples) + " tuples, expected " + std::to_string(n));
        if (a.components < 1 || a.bytes.size() != a.tuples * static_cast<std::size_t>(a.components) * sizeOf(a.type))
            throw std::invalid_argument(std::string("vtk: ") + what + " array '" + a.name + "' holds " +
                                        std::to_string(a.bytes.size()) + " bytes, not tuples x components values");
    }
}

void writeData(std::ostream& os, const char* tag, const std::vector<DataArray>& arrays) {
    if (arrays.empty()) return;
    os << "      <" << tag << ">\n";
    for (const auto& a : arrays) writeArray(os, a, "        ");
    os << "      </" << tag << ">\n";
}

const char* kHeader = "<?xml version=\"1.0\"?>\n";
const char* kFileAttrs = " version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\"";

std::string number(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
}

} // namespace

std::string base64(const unsigned char* data, std::size_t n) {
    static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((n + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 2 < n; i += 3) {
        const std::uint32_t v = (std::uint32_t(data[i]) << 16) | (std::uint32_t(data[i + 1]) << 8) | data[i + 2];
        out += kAlphabet[(v >> 18) & 63];
        out += kAlphabet[(v >> 12) & 63];
        out += kAlphabet[(v >> 6) & 63];
        out += kAlphabet[v & 63];
    }
    if (i < n) {
        const bool two = i + 1 < n;
        const std::uint32_t v = (std::uint32_t(data[i]) << 16) | (two ? std::uint32_t(data[i + 1]) << 8 : 0u);
        out += kAlphabet[(v >> 18) & 63];
        out += kAlphabet[(v >> 12) & 63];
        out += two ? kAlphabet[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

std::string xmlEscape(const std::string& text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        default: out += c;
        }
    }
    return out;
}

void writeUnstructuredGrid(std::ostream& os, const UnstructuredGrid& g) {
    const std::size_t np = g.numPoints(), nc = g.numCells();
    if (g.points.size() != 3 * np) throw std::invalid_argument("vtk: points must hold 3 values per point");
    if (g.offsets.size() != nc) throw std::invalid_argument("vtk: one offset per cell needed");
    std::int64_t prev = 0;
    for (const std::int64_t o : g.offsets) {
        if (o < prev) throw std::invalid_argument("vtk: cell offsets must not decrease");
        prev = o;
    }
    if (static_cast<std::size_t>(prev) != g.connectivity.size())
        throw std::invalid_argument("vtk: the last offset must equal the connectivity length");
    for (const std::int64_t p : g.connectivity)
        if (p < 0 || static_cast<std::size_t>(p) >= np) throw std::invalid_argument("vtk: cell names a missing point");
    checkTuples(g.pointData, np, "point");
    checkTuples(g.cellData, nc, "cell");

    os << kHeader << "<VTKFile type=\"UnstructuredGrid\"" << kFileAttrs << ">\n  <UnstructuredGrid>\n"
       << "    <Piece NumberOfPoints=\"" << np << "\" NumberOfCells=\"" << nc << "\">\n";
    writeData(os, "PointData", g.pointData);
    writeData(os, "CellData", g.cellData);
    os << "      <Points>\n";
    writeArray(os, makeArray("Points", g.points, 3), "        ");
    os << "      </Points>\n      <Cells>\n";
    writeArray(os, makeArray("connectivity", g.connectivity), "        ");
    writeArray(os, makeArray("offsets", g.offsets), "        ");
    writeArray(os, makeArray("types", g.types), "        ");
    os << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
}

void writeImageData(std::ostream& os, const ImageData& im) {
    for (int a = 0; a < 3; ++a)
        if (im.size[a] < 1) throw std::invalid_argument("vtk: image size must be >= 1 on every axis");
    const std::size_t n = static_cast<std::size_t>(im.size[0] * im.size[1] * im.size[2]);
    checkTuples(im.pointData, n, "point");
    const std::string extent = "0 " + std::to_string(im.size[0] - 1) + " 0 " + std::to_string(im.size[1] - 1) + " 0 " +
                               std::to_string(im.size[2] - 1);
    os << kHeader << "<VTKFile type=\"ImageData\"" << kFileAttrs << ">\n  <ImageData WholeExtent=\"" << extent
       << "\" Origin=\"" << number(im.origin[0]) << ' ' << number(im.origin[1]) << ' ' << number(im.origin[2])
       << "\" Spacing=\"" << number(im.spacing[0]) << ' ' << number(im.spacing[1]) << ' ' << number(im.spacing[2])
       << "\">\n    <Piece Extent=\"" << extent << "\">\n";
    writeData(os, "PointData", im.pointData);
    os << "    </Piece>\n  </ImageData>\n</VTKFile>\n";
}

void writeCollection(std::ostream& os, const std::vector<CollectionEntry>& entries) {
    os << kHeader << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
    for (const auto& e : entries)
        os << "    <DataSet timestep=\"" << number(e.time) << "\" group=\"\" part=\"" << e.part << "\" file=\""
           << xmlEscape(e.file) << "\"/>\n";
    os << "  </Collection>\n</VTKFile>\n";
}

} // namespace analysis::vtk
