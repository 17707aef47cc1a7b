#include "tests/support/ccx_deck.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace pkm::mesh::ccx {

std::string number(double v) {
  return fmt::format("{:.12e}", v);
}
double round_trip(double v) {
  return std::strtod(number(v).c_str(), nullptr);
}

namespace {
void write_set(std::ofstream& out, const std::string& name, const std::vector<std::int32_t>& nodes) {
  out << "*NSET, NSET=" << name << "\n";
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    out << nodes[i] + 1 << ((i % 10 == 9 || i + 1 == nodes.size()) ? ",\n" : ", ");
  }
}
}  // namespace

void write_deck(const std::string& path, const TubeMesh& tube, const fem::IsotropicMaterial& m,
                const std::vector<NodalForces>& cases, const std::vector<std::int32_t>& print_nodes) {
  std::ofstream out(path + ".inp");
  if (!out) throw std::runtime_error("ccx::write_deck: cannot write " + path + ".inp");
  out << "*HEADING\npkmfem tube cantilever cross-check\n*NODE, NSET=NALL\n";
  for (std::size_t i = 0; i < tube.mesh.nodes.size(); ++i) {
    const fem::Vec3& p = tube.mesh.nodes[i];
    out << i + 1 << ", " << number(p.x()) << ", " << number(p.y()) << ", " << number(p.z()) << "\n";
  }
  const bool tet = tube.mesh.type == fem::SolidType::Tet10;
  if (!tet && tube.mesh.type != fem::SolidType::Hex20) throw std::runtime_error("ccx::write_deck: tet10 or hex20 only");
  out << "*ELEMENT, TYPE=" << (tet ? "C3D10" : "C3D20") << ", ELSET=EALL\n";
  const int n = tet ? 10 : 20;
  for (std::size_t e = 0; e < tube.mesh.elements.size(); ++e) {
    // At most 16 entries per line; a trailing comma continues the element on the next line.
    out << e + 1;
    for (int a = 0; a < n; ++a) {
      out << (a == 15 ? ",\n" : ", ") << tube.mesh.elements[e][static_cast<std::size_t>(a)] + 1;
    }
    out << "\n";
  }
  write_set(out, "ROOT", tube.root_nodes);
  write_set(out, "PRINTED", print_nodes.empty() ? tube.tip_nodes : print_nodes);
  out << "*MATERIAL, NAME=STEEL\n*ELASTIC\n" << number(m.youngs_modulus_pa) << ", " << number(m.poisson_ratio) << "\n";
  out << "*SOLID SECTION, ELSET=EALL, MATERIAL=STEEL\n*BOUNDARY\nROOT, 1, 3\n";
  for (const NodalForces& c : cases) {
    out << "*STEP\n*STATIC\n*CLOAD, OP=NEW\n";
    for (const auto& [node, f] : c.forces)
      for (int k = 0; k < 3; ++k)
        if (f[k] != 0.0) out << node + 1 << ", " << k + 1 << ", " << number(f[k]) << "\n";
    out << "*NODE PRINT, NSET=PRINTED\nU\n*END STEP\n";
  }
}

int run(const std::string& path, int threads) {
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::string cmd =
      fmt::format("cd '{}' && OMP_NUM_THREADS={} ccx -i '{}' > '{}.log' 2>&1", dir, threads, base, base);
  return std::system(cmd.c_str());
}

std::vector<std::map<std::int32_t, fem::Vec3>> read_displacements(const std::string& path) {
  std::ifstream in(path + ".dat");
  if (!in) throw std::runtime_error("ccx::read_displacements: no " + path + ".dat");
  std::vector<std::map<std::int32_t, fem::Vec3>> steps;
  std::string line;
  bool in_block = false;
  while (std::getline(in, line)) {
    if (line.find("displacements (vx,vy,vz)") != std::string::npos) {
      steps.emplace_back();
      in_block = true;
      continue;
    }
    if (!in_block) continue;
    std::istringstream ls(line);
    long id = 0;
    double x = 0, y = 0, z = 0;
    if (ls >> id >> x >> y >> z) {
      steps.back()[static_cast<std::int32_t>(id - 1)] = fem::Vec3(x, y, z);
    } else if (!steps.back().empty()) {
      in_block = false;
    }
  }
  return steps;
}

NodalForces tip_force(const TubeMesh& tube, const fem::Vec3& total, const std::string& name) {
  NodalForces c{name, {}};
  const double share = 1.0 / static_cast<double>(tube.tip_nodes.size());
  fem::Vec3 f;
  for (int k = 0; k < 3; ++k) f[k] = round_trip(total[k] * share);
  for (std::int32_t n : tube.tip_nodes) c.forces.emplace_back(n, f);
  return c;
}

NodalForces tip_torque(const TubeMesh& tube, double torque, const std::string& name) {
  NodalForces c{name, {}};
  double sum_r2 = 0.0;
  for (std::int32_t n : tube.tip_nodes) {
    const fem::Vec3& p = tube.mesh.nodes[static_cast<std::size_t>(n)];
    sum_r2 += p.y() * p.y() + p.z() * p.z();
  }
  for (std::int32_t n : tube.tip_nodes) {
    const fem::Vec3& p = tube.mesh.nodes[static_cast<std::size_t>(n)];
    c.forces.emplace_back(n, fem::Vec3(0.0, round_trip(-torque * p.z() / sum_r2), round_trip(torque * p.y() / sum_r2)));
  }
  return c;
}

}  // namespace pkm::mesh::ccx
