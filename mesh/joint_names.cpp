#include "mesh/joint_names.hpp"

#include <array>

#include "core/name_table.hpp"

namespace pkm::mesh {
namespace {

struct DirectionName {
  JointDirection direction;
  JointType joint;
  const char* name;
};
constexpr std::array<DirectionName, 5> kDirections{{
    {JointDirection::spherical_radial, JointType::spherical, "radial"},
    {JointDirection::spherical_axial, JointType::spherical, "axial"},
    {JointDirection::revolute_radial_along_link, JointType::revolute, "radial_along_link"},
    {JointDirection::revolute_radial_across_clevis, JointType::revolute, "radial_across_clevis"},
    {JointDirection::revolute_axial, JointType::revolute, "axial"},
}};
constexpr core::NameTable<JointType, 2> kJoints{
    {{JointType::spherical, "spherical"}, {JointType::revolute, "revolute"}}};
constexpr core::NameTable<ContactMeasure, 2> kMeasures{
    {{ContactMeasure::secant, "secant"}, {ContactMeasure::tangent, "tangent"}}};
constexpr core::NameTable<LinkLoad, 2> kLinkLoads{
    {{LinkLoad::compression, "compression"}, {LinkLoad::tension, "tension"}}};

const DirectionName& entry(JointDirection d) noexcept {
  for (const auto& e : kDirections)
    if (e.direction == d) return e;
  return kDirections.front();  // unreachable: every enumerator is in the table
}

}  // namespace

const char* name(JointType t) noexcept {
  return core::name_in(kJoints, t);
}
const char* to_string(JointType t) noexcept {
  return t == JointType::spherical ? "S joint" : "R joint";
}
const char* name(JointDirection d) noexcept {
  return entry(d).name;
}
const char* name(ContactMeasure m) noexcept {
  return core::name_in(kMeasures, m);
}
JointType joint_of(JointDirection d) noexcept {
  return entry(d).joint;
}
std::string key(JointDirection d) {
  return std::string(name(joint_of(d))) + "_" + name(d);
}

const std::vector<JointDirection>& all_joint_directions() {
  static const std::vector<JointDirection> all = [] {
    std::vector<JointDirection> v;
    for (const auto& e : kDirections) v.push_back(e.direction);
    return v;
  }();
  return all;
}

std::vector<JointDirection> directions_of(JointType t) {
  std::vector<JointDirection> v;
  for (const auto& e : kDirections)
    if (e.joint == t) v.push_back(e.direction);
  return v;
}

std::optional<JointDirection> find_direction(JointType t, std::string_view s) {
  for (const auto& e : kDirections)
    if (e.joint == t && s == e.name) return e.direction;
  return std::nullopt;
}

std::vector<std::string> direction_names(JointType t) {
  std::vector<std::string> v;
  for (const auto d : directions_of(t)) v.emplace_back(name(d));
  return v;
}

std::optional<JointType> find_joint_type(std::string_view s) {
  return core::find_in(kJoints, s);
}
std::optional<ContactMeasure> find_contact_measure(std::string_view s) {
  return core::find_in(kMeasures, s);
}

std::vector<std::string> contact_measure_names() {
  return core::names_in(kMeasures);
}

const char* name(LinkLoad l) noexcept {
  return core::name_in(kLinkLoads, l);
}
std::optional<LinkLoad> find_link_load(std::string_view s) {
  return core::find_in(kLinkLoads, s);
}
std::vector<std::string> link_load_names() {
  return core::names_in(kLinkLoads);
}

}  // namespace pkm::mesh
