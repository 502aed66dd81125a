// SPDX-License-Identifier: MIT
// lbm-validate: runs one validation case and prints one CSV line
//   case,collision,tau,resolution,cells,error,value,reference,steps,seconds
// Usage: lbm-validate poiseuille|zickhomsy <BGK|TRT> <tau> <resolution> [c] [eq28|eq29|eq33] [--max-steps N]
//   poiseuille: resolution = channel width W in cells (body-force driven)
//   zickhomsy:  resolution = cells per sphere diameter, c = solid fraction (default 0.125), PSM solid
//               operator (default eq28, Noble & Torczynski)
//   --max-steps: step cap (default 2,000,000 Poiseuille, 200,000 Zick-Homsy)
// Exit status: 0 converged (line printed); 1 the cap was reached before the steady state ("not converged
// after N steps, last relative change X" on stderr, no CSV line: an unconverged number is no result);
// 2 bad arguments.
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <cstdlib>
#include <string>
#include <vector>

#include "lbm/cases/ValidationCases.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> args;
  long maxSteps = -1;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--max-steps" && k + 1 < argc) maxSteps = std::atol(argv[++k]);
    else args.push_back(a);
  }
  if (args.size() < 4 || maxSteps == 0 || maxSteps < -1) {
    std::fprintf(stderr, "usage: lbm-validate poiseuille|zickhomsy BGK|TRT tau resolution [c] [eq28|eq29|eq33] "
                         "[--max-steps N]\n");
    return 2;
  }
  const std::string which = args[0], model = args[1];
  const double tau = std::atof(args[2].c_str()), res = std::atof(args[3].c_str());
  const lbm::CollisionModel m = model == "BGK" ? lbm::CollisionModel::BGK : lbm::CollisionModel::TRT;
  lbm::cases::CaseResult r;
  std::string name = which;
  try {
    if (which == "poiseuille") {
      r = lbm::cases::planePoiseuille(int(res), m, tau, false, maxSteps > 0 ? int(maxSteps) : 2000000);
    } else if (which == "zickhomsy") {
      const double c = args.size() > 4 ? std::atof(args[4].c_str()) : 0.125;
      const std::string op = args.size() > 5 ? args[5] : "eq28";
      const lbm::SolidOperator so = op == "eq29"   ? lbm::SolidOperator::Superposition
                                    : op == "eq33" ? lbm::SolidOperator::SolidEquilibrium
                                                   : lbm::SolidOperator::NobleTorczynski;
      r = lbm::cases::zickHomsy(c, res, m, tau, so, 1e-6, maxSteps > 0 ? int(maxSteps) : 200000);
      char buf[64];
      std::snprintf(buf, sizeof buf, "_c%.3f_%s", c, op.c_str());
      name += buf;
    } else {
      std::fprintf(stderr, "unknown case %s\n", which.c_str());
      return 2;
    }
  } catch (const lbm::cases::NotConverged& e) {
    std::fprintf(stderr, "lbm-validate: %s %s tau %s resolution %s: %s\n", which.c_str(), model.c_str(),
                 args[2].c_str(), args[3].c_str(), e.what());
    return 1;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "lbm-validate: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) { // lbm::SolverError: the run blew up
    std::fprintf(stderr, "lbm-validate: %s\n", e.what());
    return 1;
  }
  std::printf("%s,%s,%.3f,%g,%d,%.6e,%.6e,%.6e,%d,%.3f\n", name.c_str(), model.c_str(), tau, res, r.cells, r.error,
              r.value, r.reference, r.steps, r.seconds);
  return 0;
}
