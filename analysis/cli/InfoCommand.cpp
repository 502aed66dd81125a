// SPDX-License-Identifier: MIT
// `fluidise info SNAPSHOT`: what a snapshot holds.
#include <algorithm>
#include <iostream>

#include <boost/program_options.hpp>

#include "CliSupport.hpp"
#include "ContactNetwork.hpp"
#include "snapshot/SnapshotIO.hpp"

namespace po = boost::program_options;

namespace cli {

int runInfo(int argc, char** argv) {
    return guarded("info", [&] {
        po::options_description desc("usage: fluidise info SNAPSHOT\nCounts, box, time and optional groups of a snapshot.\noptions");
        desc.add_options()("help,h", "this help");
        po::variables_map vm;
        if (!parseCommandLine(std::vector<std::string>(argv, argv + argc), desc, "snapshot", vm)) return kExitOk;
        if (!vm.count("snapshot") || vm["snapshot"].as<std::vector<std::string>>().size() != 1)
            throw UsageError("give exactly one SNAPSHOT");
        const std::string file = vm["snapshot"].as<std::vector<std::string>>().front();
        snapshot::Snapshot s;
        try {
            s = snapshot::readSnapshot(file);
        } catch (const snapshot::SnapshotError& e) {
            throw InputError(e.what());
        }
        const analysis::ContactNetwork net(s);
        const auto& d = s.domain;
        std::cout.precision(9);
        std::cout << "file: " << file << "\nsource: " << s.source << "\ntime: " << s.time << " s\nstep: " << s.step
                  << "\nparticles: " << s.particles.size() << " (" << (s.particles.mass.empty() ? "density" : "mass")
                  << " given)\ncontacts: " << s.contacts.size() << " (particle-particle "
                  << s.contacts.size() - net.numWallContacts() << ", wall " << net.numWallContacts()
                  << ", compressive particle-particle " << net.numContacts() << ")\n";
        std::cout << "box_min: " << d.boxMin[0] << " " << d.boxMin[1] << " " << d.boxMin[2] << " m\nbox_max: "
                  << d.boxMax[0] << " " << d.boxMax[1] << " " << d.boxMax[2] << " m\nperiodic: " << d.periodic[0]
                  << " " << d.periodic[1] << " " << d.periodic[2] << "\ngravity: " << d.gravity[0] << " "
                  << d.gravity[1] << " " << d.gravity[2] << " m/s^2\n";
        if (s.particles.size() > 0) {
            double top = s.particles.position[0][2] + s.particles.radius[0];
            double rmin = s.particles.radius[0], rmax = rmin;
            for (std::size_t p = 0; p < s.particles.size(); ++p) {
                top = std::max(top, s.particles.position[p][2] + s.particles.radius[p]);
                rmin = std::min(rmin, s.particles.radius[p]);
                rmax = std::max(rmax, s.particles.radius[p]);
            }
            std::cout << "bed top (max z + r): " << top << " m\nradius: " << rmin << " .. " << rmax << " m\n";
        }
        if (s.fluid)
            std::cout << "fluid: present (" << s.fluid->profileZ.size() << " slices, rho_f " << s.fluid->rhoF
                      << " kg/m^3, nu_f " << s.fluid->nuF << " m^2/s)\n";
        else
            std::cout << "fluid: absent\n";
        if (s.fluid && s.fluid->field) {
            const auto& f = *s.fluid->field;
            std::cout << "fluid field: " << f.size[0] << " x " << f.size[1] << " x " << f.size[2] << " cells, spacing "
                      << f.spacing << " m, origin " << f.origin[0] << " " << f.origin[1] << " " << f.origin[2] << " m\n";
        }
        return kExitOk;
    });
}

} // namespace cli
