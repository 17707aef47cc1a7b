#include "analytic/model_options.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <array>
#include <cmath>
#include <utility>

#include "analytic/errors.hpp"
#include "core/name_table.hpp"

namespace pkm::analytic {

namespace {

using core::NameTable;

constexpr NameTable<ModelKind, 2> kModel{{{ModelKind::paper, "paper"}, {ModelKind::consistent, "consistent"}}};
constexpr NameTable<ReferencePoint, 3> kPoint{{{ReferencePoint::origin, "origin"},
                                               {ReferencePoint::platform_centre, "platform_centre"},
                                               {ReferencePoint::end_link_tip, "end_link_tip"}}};
constexpr NameTable<Homogenisation, 3> kHom{
    {{Homogenisation::divide, "divide"}, {Homogenisation::multiply, "multiply"}, {Homogenisation::none, "none"}}};
constexpr NameTable<LinkSection, 2> kSection{
    {{LinkSection::table2_rounded, "table2_rounded"}, {LinkSection::exact_tube, "exact_tube"}}};
constexpr NameTable<UnitReading, 2> kUnits{
    {{UnitReading::si, "si"}, {UnitReading::millimetre_lengths, "millimetre_lengths"}}};
constexpr NameTable<ActuationCombination, 2> kComb{
    {{ActuationCombination::series, "series"}, {ActuationCombination::parallel, "parallel"}}};
constexpr NameTable<DriveComplianceSign, 3> kSign{{{DriveComplianceSign::signed_projection, "signed"},
                                                   {DriveComplianceSign::absolute_projection, "absolute"},
                                                   {DriveComplianceSign::omitted, "omitted"}}};
constexpr NameTable<ActuationRowScaling, 2> kRow{
    {{ActuationRowScaling::inverse_projection, "inverse_projection"}, {ActuationRowScaling::none, "none"}}};

template <class E, std::size_t N>
E parse(const NameTable<E, N>& t, std::string_view s, const char* what) {
  if (const auto e = core::find_in(t, s)) return *e;
  throw OptionsError(fmt::format("unknown {} \"{}\" (allowed: {})", what, s, fmt::join(core::names_in(t), ", ")));
}

}  // namespace

ModelOptions consistent_counterpart(ModelOptions o) noexcept {
  const ModelOptions d = default_options(ModelKind::consistent);
  o.model = ModelKind::consistent;
  o.actuation_combination = d.actuation_combination;
  o.drive_compliance_sign = d.drive_compliance_sign;
  o.actuation_row_scaling = d.actuation_row_scaling;
  return o;
}

void validate(const ModelOptions& o) {
  if (!(std::isfinite(o.characteristic_length_m) && o.characteristic_length_m >= 0.0)) {
    throw OptionsError(
        fmt::format("characteristic_length_m = {} must be finite and >= 0 (0 selects the platform side a)",
                    o.characteristic_length_m));
  }
  if (o.model == ModelKind::consistent) {
    const ModelOptions d;
    if (o.actuation_combination != d.actuation_combination) {
      throw OptionsError(
          "actuation_combination applies to model = paper only (the consistent model is series by construction)");
    }
    if (o.drive_compliance_sign != d.drive_compliance_sign) {
      throw OptionsError(
          "drive_compliance_sign applies to model = paper only (the consistent model maps the drive "
          "compliance onto the link as (k.s1)^2 C)");
    }
    if (o.actuation_row_scaling != d.actuation_row_scaling) {
      throw OptionsError(
          "actuation_row_scaling applies to model = paper only (the consistent model has no row scaling)");
    }
  }
}

const char* to_string(ModelKind v) noexcept {
  return core::name_in(kModel, v);
}
const char* to_string(ReferencePoint v) noexcept {
  return core::name_in(kPoint, v);
}
const char* to_string(Homogenisation v) noexcept {
  return core::name_in(kHom, v);
}
const char* to_string(LinkSection v) noexcept {
  return core::name_in(kSection, v);
}
const char* to_string(UnitReading v) noexcept {
  return core::name_in(kUnits, v);
}
const char* to_string(ActuationCombination v) noexcept {
  return core::name_in(kComb, v);
}
const char* to_string(DriveComplianceSign v) noexcept {
  return core::name_in(kSign, v);
}
const char* to_string(ActuationRowScaling v) noexcept {
  return core::name_in(kRow, v);
}
ModelKind parse_model_kind(std::string_view s) {
  return parse(kModel, s, "model");
}
ReferencePoint parse_reference_point(std::string_view s) {
  return parse(kPoint, s, "reference_point");
}
Homogenisation parse_homogenisation(std::string_view s) {
  return parse(kHom, s, "homogenisation");
}
LinkSection parse_link_section(std::string_view s) {
  return parse(kSection, s, "link_section");
}
UnitReading parse_unit_reading(std::string_view s) {
  return parse(kUnits, s, "units");
}
ActuationCombination parse_actuation_combination(std::string_view s) {
  return parse(kComb, s, "actuation_combination");
}
DriveComplianceSign parse_drive_compliance_sign(std::string_view s) {
  return parse(kSign, s, "drive_compliance_sign");
}
ActuationRowScaling parse_actuation_row_scaling(std::string_view s) {
  return parse(kRow, s, "actuation_row_scaling");
}
std::vector<std::string> model_kind_names() {
  return core::names_in(kModel);
}
std::vector<std::string> reference_point_names() {
  return core::names_in(kPoint);
}
std::vector<std::string> homogenisation_names() {
  return core::names_in(kHom);
}
std::vector<std::string> link_section_names() {
  return core::names_in(kSection);
}
std::vector<std::string> unit_reading_names() {
  return core::names_in(kUnits);
}
std::vector<std::string> actuation_combination_names() {
  return core::names_in(kComb);
}
std::vector<std::string> drive_compliance_sign_names() {
  return core::names_in(kSign);
}
std::vector<std::string> actuation_row_scaling_names() {
  return core::names_in(kRow);
}

}  // namespace pkm::analytic
