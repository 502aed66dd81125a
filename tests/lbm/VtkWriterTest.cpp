// SPDX-License-Identifier: MIT
// Legacy-VTK output: header naming the grid and the byte count of 3 scalar + 1 vector float fields.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "lbm/vtk/VtkWriter.hpp"

namespace lbm {
namespace {

TEST(VtkWriter, WritesStructuredPointsWithAllFields) {
  SolverParams p;
  p.nx = 5;
  p.ny = 4;
  p.nz = 3;
  LbmSolver s(p);
  const Real pos[3] = {2.5, 2, 1.5}, vel[3] = {}, r[1] = {1.2};
  s.setParticles(1, pos, vel, nullptr, r);
  const std::string path = testing::TempDir() + "lbm_vtk_test.vtk";
  writeVtk(s, path);
  std::ifstream is(path, std::ios::binary);
  std::stringstream ss;
  ss << is.rdbuf();
  const std::string text = ss.str();
  EXPECT_NE(text.find("DIMENSIONS 6 5 4"), std::string::npos);
  EXPECT_NE(text.find("CELL_DATA 60"), std::string::npos);
  for (const char* field : {"density", "excess_pressure", "solid_fraction", "VECTORS velocity"})
    EXPECT_NE(text.find(field), std::string::npos) << field;
  // 3 scalars + 3 vector components of 60 cells, 4-byte floats, plus the ASCII header lines
  EXPECT_GT(text.size(), std::size_t(6 * 60 * 4));
  EXPECT_LT(text.size(), std::size_t(6 * 60 * 4 + 600));
  std::remove(path.c_str());
  EXPECT_THROW(writeVtk(s, "/nonexistent-dir/x.vtk"), std::runtime_error);
}

} // namespace
} // namespace lbm
