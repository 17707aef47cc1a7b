#pragma once
// Every reading of the paper's stiffness model that the text leaves open, as a named option.
// The defaults are the readings that reproduce the printed K10 (docs/analytic.md, "Options").
#include <string>
#include <string_view>
#include <vector>

namespace pkm::analytic {

/// Which stiffness model.
///  paper:      Eqs. 27-43 as printed: K = Ja^T Ka Ja + Jc^T Kc Jc, Ja rows scaled by 1/(k.s1).
///  consistent: the same assumptions carried through without the row scaling: each limb is
///              an axial spring along its link and a bending spring along its R axis at Si.
enum class ModelKind { paper, consistent };

/// The point about which moments are taken and twists are expressed (frame O in all cases).
enum class ReferencePoint { origin, platform_centre, end_link_tip };

/// The homogenisation of Eq. 37 by the characteristic length a. With t = [dp; dtheta] and
/// H = diag(I3, I3 s):  divide: s = 1/a (the rotational columns of J divided by a; every
///  entry of H K H is then in N/m), multiply: s = a, none: s = 1 (physical units).
enum class Homogenisation { divide, multiply, none };

/// A and Iz: Table 2's printed (rounded) values, or the exact 10/7 mm tube (4.0055e-5 m^2,
/// 3.7302e-10 m^4). The exact tube is the default: with the rounded A, K10's K55 misses its
/// printed digit by 2.8 half-units at the best pose (docs/analytic.md, "Fit").
enum class LinkSection { table2_rounded, exact_tube };

/// Units in which the model's lengths enter Eqs. 41-43 and the moment arms:
///  si: metres (Table 2 is SI);  millimetre_lengths: link lengths and positions in mm with
///  Table 2 unchanged (a mixed-unit reading; K is then not in SI and is reported as is).
enum class UnitReading { si, millimetre_lengths };

/// Eq. 43a: series, Ka = (Ca + Cl + 1/Ksp + 1/Krp)^-1 as printed; parallel, Ka = 1/Ca +
/// 1/Cl + Ksp + Krp (the springs side by side, an alternative reading of the garbled form).
enum class ActuationCombination { series, parallel };

/// The drive compliance term of Eq. 40, Ca = (k.s1) mu_c ds p / (2 Ksm):
///  signed: k.s1 as is (negative for every limb of this leg: the link leans back from the
///          slider's push direction), absolute: |k.s1|, omitted: Ca = 0.
enum class DriveComplianceSign { signed_projection, absolute_projection, omitted };

/// The row scaling of Ja (Eq. 36): inverse_projection divides each actuation row by k.s1
/// (so Ja maps a twist to slider displacements), none leaves the unit wrench.
enum class ActuationRowScaling { inverse_projection, none };

/// All options. Plain data; validate() is the one place they are checked.
struct ModelOptions {
  ModelKind model = ModelKind::paper;
  ReferencePoint reference_point = ReferencePoint::origin;
  Homogenisation homogenisation = Homogenisation::divide;
  /// a of Eq. 37; 0 selects the mechanism's platform side (Table 1: 280 mm).
  double characteristic_length_m = 0.0;
  LinkSection section = LinkSection::exact_tube;
  UnitReading units = UnitReading::si;
  // Readings of the paper's model only (validate() rejects non-defaults with `consistent`).
  ActuationCombination actuation_combination = ActuationCombination::series;
  DriveComplianceSign drive_compliance_sign = DriveComplianceSign::signed_projection;
  ActuationRowScaling actuation_row_scaling = ActuationRowScaling::inverse_projection;
};

/// The paper-reproducing defaults, for `model`.
[[nodiscard]] inline ModelOptions default_options(ModelKind model = ModelKind::paper) noexcept {
  ModelOptions o;
  o.model = model;
  return o;
}

/// The self-consistent model in the convention of `o`: the same reference point,
/// homogenisation, characteristic length, link section and unit reading, with the consistent
/// model's own actuation (the paper-only readings at their defaults). The one definition of
/// "the consistent counterpart" that the assumption chain, the batch and the reports use.
[[nodiscard]] ModelOptions consistent_counterpart(ModelOptions o) noexcept;

/// Throws OptionsError naming the first option that cannot be used: a characteristic
/// length that is negative or not finite, or a paper-only reading changed from its
/// default while model = consistent (it would be silently ignored otherwise).
void validate(const ModelOptions& o);

// Names of the options' values, as used in case files ([analytic]), on the command line
// and in reports. parse_* throw OptionsError listing the allowed names.
[[nodiscard]] const char* to_string(ModelKind v) noexcept;
[[nodiscard]] const char* to_string(ReferencePoint v) noexcept;
[[nodiscard]] const char* to_string(Homogenisation v) noexcept;
[[nodiscard]] const char* to_string(LinkSection v) noexcept;
[[nodiscard]] const char* to_string(UnitReading v) noexcept;
[[nodiscard]] const char* to_string(ActuationCombination v) noexcept;
[[nodiscard]] const char* to_string(DriveComplianceSign v) noexcept;
[[nodiscard]] const char* to_string(ActuationRowScaling v) noexcept;
[[nodiscard]] ModelKind parse_model_kind(std::string_view s);
[[nodiscard]] ReferencePoint parse_reference_point(std::string_view s);
[[nodiscard]] Homogenisation parse_homogenisation(std::string_view s);
[[nodiscard]] LinkSection parse_link_section(std::string_view s);
[[nodiscard]] UnitReading parse_unit_reading(std::string_view s);
[[nodiscard]] ActuationCombination parse_actuation_combination(std::string_view s);
[[nodiscard]] DriveComplianceSign parse_drive_compliance_sign(std::string_view s);
[[nodiscard]] ActuationRowScaling parse_actuation_row_scaling(std::string_view s);

/// The allowed names of each option (for messages and case-file validation).
[[nodiscard]] std::vector<std::string> model_kind_names();
[[nodiscard]] std::vector<std::string> reference_point_names();
[[nodiscard]] std::vector<std::string> homogenisation_names();
[[nodiscard]] std::vector<std::string> link_section_names();
[[nodiscard]] std::vector<std::string> unit_reading_names();
[[nodiscard]] std::vector<std::string> actuation_combination_names();
[[nodiscard]] std::vector<std::string> drive_compliance_sign_names();
[[nodiscard]] std::vector<std::string> actuation_row_scaling_names();

}  // namespace pkm::analytic
