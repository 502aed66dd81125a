// SPDX-License-Identifier: MIT
// lbm-validate: runs one validation case and prints one CSV line
//   case,collision,tau,resolution,cells,error,value,reference,steps,seconds
// Usage: lbm-validate poiseuille|zickhomsy <BGK|TRT> <tau> <resolution> [c] [eq28|eq29|eq33]
//   poiseuille: resolution = channel width W in cells (body-force driven)
//   zickhomsy:  resolution = cells per sphere diameter, c = solid fraction (default 0.125), PSM solid
//               operator (default eq28, Noble & Torczynski)
#include <cstdio>
#include <cstdlib>
#include <string>

#include "lbm/cases/ValidationCases.hpp"

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: lbm-validate poiseuille|zickhomsy BGK|TRT tau resolution [c] [eq28|eq29|eq33]\n");
    return 2;
  }
  const std::string which = argv[1], model = argv[2];
  const double tau = std::atof(argv[3]), res = std::atof(argv[4]);
  const lbm::CollisionModel m = model == "BGK" ? lbm::CollisionModel::BGK : lbm::CollisionModel::TRT;
  lbm::cases::CaseResult r;
  std::string name = which;
  if (which == "poiseuille") {
    r = lbm::cases::planePoiseuille(int(res), m, tau, false);
  } else if (which == "zickhomsy") {
    const double c = argc > 5 ? std::atof(argv[5]) : 0.125;
    const std::string op = argc > 6 ? argv[6] : "eq28";
    const lbm::SolidOperator so = op == "eq29"   ? lbm::SolidOperator::Superposition
                                  : op == "eq33" ? lbm::SolidOperator::SolidEquilibrium
                                                 : lbm::SolidOperator::NobleTorczynski;
    r = lbm::cases::zickHomsy(c, res, m, tau, so);
    char buf[64];
    std::snprintf(buf, sizeof buf, "_c%.3f_%s", c, op.c_str());
    name += buf;
  } else {
    std::fprintf(stderr, "unknown case %s\n", which.c_str());
    return 2;
  }
  std::printf("%s,%s,%.3f,%g,%d,%.6e,%.6e,%.6e,%d,%.3f\n", name.c_str(), model.c_str(), tau, res, r.cells, r.error,
              r.value, r.reference, r.steps, r.seconds);
  return 0;
}
