#pragma once
// Architecture of the 2-PrRS+PR(P)S metamorphic leg (Tian et al. 2019, Table 1), in SI units.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/units.hpp"

namespace pkm::geometry {

/// The two 3-PRS phases of the metamorphic leg that the paper analyses.
///  I:   rR axes along Y (limb planes of limbs 1, 2 are vertical), PR(P)S limb locked at l;
///       independent pose coordinates (alpha, beta, zc).
///  III: rR axes turned to Z (limbs 1, 2 lie in the horizontal plane z = 0), PR(P)S limb
///       locked at L; independent pose coordinates (alpha', gamma, yc).
enum class Configuration { I, III };

[[nodiscard]] const char* to_string(Configuration c) noexcept;
/// The configuration named `name` ("I", "III"); none for another name.
[[nodiscard]] std::optional<Configuration> find_configuration(std::string_view name) noexcept;
/// "I", "III".
[[nodiscard]] std::vector<std::string> configuration_names();

/// Table 1 plus the readings the paper leaves open (see docs/theory.md, "Geometry").
/// All lengths in metres, angles in radians.
struct LegParameters {
  double platform_side_m = 0.280;                    ///< a: side of the S-joint triangle
  double link_length_prrs_m = 0.280;                 ///< l1: links B1S1, B2S2
  double link_length_prps_config1_m = 0.260;         ///< l: link B3S3 in configuration I
  double link_length_prps_config3_m = 0.357;         ///< L: link B3S3 in configuration III
  double dc_m = 0.040;                               ///< dc: PR(P)S actuator end to PrRS centre line
  double end_link_m = 0.180;                         ///< b: end link, along the platform's +z1 axis
  double actuator_zero_length_m = 0.250;             ///< Sd0: actuator length at zero stroke
  double stroke_max_m = 0.150;                       ///< Sd: maximum stroke of every actuator
  double segment_initial_m = 0.100;                  ///< Sd1: initial segment of the PrRS stroke
  double segment_middle_m = 0.020;                   ///< Sd2
  double segment_end_m = 0.030;                      ///< Sd3
  double s_joint_min_rad = core::deg_to_rad(15.0);   ///< theta_min
  double s_joint_max_rad = core::deg_to_rad(165.0);  ///< theta_max
  double r_joint_min_rad = core::deg_to_rad(15.0);   ///< delta_min
  double r_joint_max_rad = core::deg_to_rad(165.0);  ///< delta_max
  double link_diameter_m = 0.010;                    ///< d of Eq. 14 (10/7 mm tube of Table 2)
  /// Distance D0 from O to the slider end (the R-joint centre Bi) at zero stroke. Table 1
  /// does not pin it; the defaults are the readings that reproduce the printed K10 (the
  /// configuration-I home, `pkmfem analytic fit --target K10 --vary d0`): D0 = 265 mm for the
  /// PrRS limbs (both strokes zero with a parallel platform then puts zc at 250.549 mm), and
  /// 310 mm for the PR(P)S limb (the K30 fit puts its slider at 460 mm, stated to be the
  /// maximal stroke Sd = 150 mm). The K30 fit lands on PrRS sliders at 390 mm = 270 + Sd1 + Sd2,
  /// so cases/config3_home.toml sets the PrRS value to 270 mm: the two printed matrices are
  /// 5 mm apart on this reading (docs/theory.md, "The zero-stroke offset D0").
  double zero_stroke_position_prrs_m = 0.265;
  double zero_stroke_position_prps_m = 0.310;
};

/// Table 1 of the paper with the default readings above.
[[nodiscard]] LegParameters tian2019_parameters() noexcept;

/// Throws ParameterError naming the first parameter that cannot describe a mechanism.
void validate(const LegParameters& p);

/// Length of link BiSi (limb = 0, 1, 2) in the given configuration, metres.
[[nodiscard]] inline double link_length_m(const LegParameters& p, Configuration c, int limb) noexcept {
  if (limb < 2) return p.link_length_prrs_m;
  return c == Configuration::I ? p.link_length_prps_config1_m : p.link_length_prps_config3_m;
}

/// Zero-stroke slider position D0 of limb (0, 1, 2), metres.
[[nodiscard]] inline double zero_stroke_position_m(const LegParameters& p, int limb) noexcept {
  return limb < 2 ? p.zero_stroke_position_prrs_m : p.zero_stroke_position_prps_m;
}

/// Allowed stroke interval [min, max] of limb (0, 1, 2) in a configuration (Section 1.2):
/// the PrRS strokes stay in the initial segment [0, Sd1] in configuration I and in the end
/// segment [Sd1+Sd2, Sd1+Sd2+Sd3] in configuration III; the PR(P)S stroke spans [0, Sd].
[[nodiscard]] std::array<double, 2> stroke_range_m(const LegParameters& p, Configuration c, int limb) noexcept;

}  // namespace pkm::geometry
