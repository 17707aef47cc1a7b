#include "casefile/fe_section.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "casefile/case_error.hpp"
#include "casefile/detail/sections.hpp"
#include "core/name_table.hpp"
#include "core/units.hpp"

namespace pkm::casefile {

const char* to_string(FeDiscretisation d) noexcept {
  switch (d) {
    case FeDiscretisation::beam:
      return "beam";
    case FeDiscretisation::solid:
      return "solid";
    case FeDiscretisation::solid_reduced:
      return "solid_reduced";
  }
  return "?";
}
namespace {
constexpr core::NameTable<fem::BeamTheory, 2> kBeamTheoryNames{
    {{fem::BeamTheory::EulerBernoulli, "euler_bernoulli"}, {fem::BeamTheory::Timoshenko, "timoshenko"}}};
}  // namespace

const char* to_string(fem::BeamTheory t) noexcept {
  return core::name_in(kBeamTheoryNames, t);
}

std::vector<std::string> beam_theory_names() {
  return core::names_in(kBeamTheoryNames);
}

const char* to_string(JointMatrixSource s) noexcept {
  return s == JointMatrixSource::joints_section ? "joints_section" : "joint_stiffness_file";
}

std::string describe(const FeSpec& fe) {
  const bool from_file = (fe.joint_springs == mesh::JointRepresentation::bonded_solids ||
                          fe.joint_springs == mesh::JointRepresentation::contact_tangent_solids) &&
                         fe.joint_matrices == JointMatrixSource::joint_stiffness_file;
  const std::string contact =
      fe.joint_springs == mesh::JointRepresentation::contact_tangent_solids
          ? fmt::format(" (preloaded with the link in {})", mesh::name(fe.joint_contact_link_load))
          : std::string();
  const std::string tail =
      fmt::format("joint springs {}{}{}, Poisson ratio {}", mesh::to_string(fe.joint_springs),
                  from_file ? " (matrices from the joint stiffness file)" : "", contact, fe.poisson_ratio);
  if (fe.discretisation == FeDiscretisation::beam) {
    return fmt::format("beam, {}, {} elements per link, {}", to_string(fe.beam_theory), fe.elements_per_link, tail);
  }
  const auto& s = fe.solid;
  const std::string mesh = s.element == fem::SolidType::Tet10
                               ? fmt::format("tet10, element size {:g} mm", s.element_size_m * 1e3)
                               : fmt::format("hex20, {} radial x {} circumferential, axial {:g} mm", s.radial_divisions,
                                             s.circumferential_divisions, s.axial_element_length_m * 1e3);
  const char* what = fe.discretisation == FeDiscretisation::solid ? "solid" : "solid, links as superelements";
  return fmt::format("{}, {}, {} face coupling, {}", what, mesh, mesh::to_string(s.coupling), tail);
}

fem::BeamTheory parse_beam_theory(const std::string& s) {
  if (const auto t = core::find_in(kBeamTheoryNames, s)) return *t;
  throw CaseError(
      fmt::format("beam theory \"{}\" is not one of: {}", s, fmt::join(core::names_in(kBeamTheoryNames), ", ")));
}
FeDiscretisation parse_discretisation(const std::string& s) {
  if (s == "beam") return FeDiscretisation::beam;
  if (s == "solid") return FeDiscretisation::solid;
  if (s == "solid_reduced") return FeDiscretisation::solid_reduced;
  throw CaseError(fmt::format("FE discretisation \"{}\" is not one of: beam, solid, solid_reduced", s));
}
mesh::JointRepresentation parse_joint_springs(const std::string& s) {
  if (const auto j = mesh::find_joint_representation(s)) return *j;
  throw CaseError(
      fmt::format("joint springs \"{}\" is not one of: {}", s, fmt::join(mesh::joint_representation_names(), ", ")));
}

FeSpec parse_fe(TableReader r) {
  FeSpec f;
  if (auto d = r.optional_string("discretisation", {"beam", "solid", "solid_reduced"}))
    f.discretisation = parse_discretisation(*d);
  if (auto t = r.optional_string("beam_theory", core::names_in(kBeamTheoryNames)))
    f.beam_theory = parse_beam_theory(*t);
  if (auto n = r.optional_integer("elements_per_link", 1, 10000)) f.elements_per_link = static_cast<int>(*n);
  if (auto j = r.optional_string("joint_springs", mesh::joint_representation_names()))
    f.joint_springs = parse_joint_springs(*j);
  if (auto m = r.optional_string("joint_matrices", {"joints_section", "joint_stiffness_file"})) {
    f.joint_matrices =
        *m == "joints_section" ? JointMatrixSource::joints_section : JointMatrixSource::joint_stiffness_file;
  }
  if (auto l = r.optional_string("joint_contact_link_load", mesh::link_load_names()))
    f.joint_contact_link_load = *mesh::find_link_load(*l);
  if (auto nu = r.optional_number("poisson_ratio")) {
    if (!(*nu > -1.0 && *nu < 0.5)) {
      throw CaseError(fmt::format("{}: value {} out of range (-1, 0.5)", r.where("poisson_ratio"), *nu));
    }
    f.poisson_ratio = *nu;
  }
  if (auto e = r.optional_string("solid_element", {"tet10", "hex20"})) {
    f.solid.element = *e == "tet10" ? fem::SolidType::Tet10 : fem::SolidType::Hex20;
  }
  if (auto h = r.optional_number("element_size_mm")) {
    r.require_range("element_size_mm", *h, 0.05, 50.0, "mm");
    f.solid.element_size_m = core::mm_to_m(*h);
  }
  if (auto n = r.optional_integer("hex_radial_divisions", 1, 64)) f.solid.radial_divisions = static_cast<int>(*n);
  if (auto n = r.optional_integer("hex_circumferential_divisions", 4, 1024)) {
    if (*n % 4 != 0) {
      throw CaseError(
          fmt::format("{}: value {} must be a multiple of 4", r.where("hex_circumferential_divisions"), *n));
    }
    f.solid.circumferential_divisions = static_cast<int>(*n);
  }
  if (auto h = r.optional_number("hex_axial_element_length_mm")) {
    r.require_range("hex_axial_element_length_mm", *h, 0.05, 100.0, "mm");
    f.solid.axial_element_length_m = core::mm_to_m(*h);
  }
  if (auto c = r.optional_string("face_coupling", {"rigid", "distributing"})) {
    f.solid.coupling = *c == "rigid" ? mesh::FaceCoupling::rigid : mesh::FaceCoupling::distributing;
  }
  r.finish();
  return f;
}

}  // namespace pkm::casefile
