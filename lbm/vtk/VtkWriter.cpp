// SPDX-License-Identifier: MIT
#include "lbm/vtk/VtkWriter.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace lbm {

namespace {
void putBigEndian(std::ofstream& os, float v) {
  std::uint32_t b;
  std::memcpy(&b, &v, 4);
  const unsigned char bytes[4] = {static_cast<unsigned char>(b >> 24), static_cast<unsigned char>(b >> 16),
                                  static_cast<unsigned char>(b >> 8), static_cast<unsigned char>(b)};
  os.write(reinterpret_cast<const char*>(bytes), 4);
}
} // namespace

void writeVtk(LbmSolver& solver, const std::string& path) {
  const Grid& g = solver.grid();
  const std::size_t N = g.cells();
  const std::vector<Real>& rho = solver.density();
  const std::vector<Real>& u = solver.velocity();
  const std::vector<Real> eps = solver.solidFraction();
  std::ofstream os(path, std::ios::binary);
  if (!os) throw std::runtime_error("lbm::writeVtk: cannot open " + path);
  os << "# vtk DataFile Version 3.0\nfluidise lbm fields (lattice units), step " << solver.stepCount()
     << "\nBINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS " << g.nx + 1 << ' ' << g.ny + 1 << ' ' << g.nz + 1
     << "\nORIGIN 0 0 0\nSPACING 1 1 1\nCELL_DATA " << N << "\n";
  os << "SCALARS density float 1\nLOOKUP_TABLE default\n";
  for (std::size_t n = 0; n < N; ++n) putBigEndian(os, float(rho[n]));
  os << "\nSCALARS excess_pressure float 1\nLOOKUP_TABLE default\n";
  for (std::size_t n = 0; n < N; ++n) putBigEndian(os, float(d3q19::cs2 * (rho[n] - solver.params().rho0)));
  os << "\nSCALARS solid_fraction float 1\nLOOKUP_TABLE default\n";
  for (std::size_t n = 0; n < N; ++n) putBigEndian(os, float(eps[n]));
  os << "\nVECTORS velocity float\n";
  for (std::size_t n = 0; n < N; ++n)
    for (int a = 0; a < 3; ++a) putBigEndian(os, float(u[a * N + n]));
  os << "\n";
  if (!os) throw std::runtime_error("lbm::writeVtk: write failed for " + path);
}

} // namespace lbm
