#pragma once
// The [study] section of a case file: which poses a batch runs (pose sets), which models it
// evaluates at each, and what it writes besides the results store. SI units after load.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "geometry/pose.hpp"
#include "geometry/workspace.hpp"

namespace pkm::casefile {

/// A model a study evaluates at every pose.
///  analytic_paper / analytic_consistent: the virtual-work model (analytic::ModelKind) in the
///    case's [analytic] convention (the paper-only readings are reset to their defaults for
///    the consistent model, which rejects them);
///  fe_beam: the beam FE leg of pipeline::evaluate_fe with the case's [fe] settings;
///  fe_solid: the solid (tube) FE leg of pipeline::evaluate_fe with the case's [fe] solid settings;
///    when evaluate_fe cannot build it, the error is recorded against the model at each pose;
///  fe_solid_reduced: the same solid leg with its link bodies condensed once into
///    superelements (FeDiscretisation::solid_reduced): the solid's stiffness at beam cost;
///  fe_beam_joint_solids / fe_solid_reduced_joint_solids: fe_beam / fe_solid_reduced with the
///    joints as the [joints] bonded solids (joint_springs = bonded_solids, whatever [fe] says);
///  fe_solid_reduced_extrapolated: fe_solid_reduced on three tet10 meshes, element sizes
///    h r^2, h r and h ([fe] element_size_mm = h, r = extrapolation_ratio), Richardson-
///    extrapolated entry by entry and eigenvalue by eigenvalue with their observed orders
///    (fem/richardson_stiffness.hpp).
enum class StudyModel {
  analytic_paper,
  analytic_consistent,
  fe_beam,
  fe_solid,
  fe_solid_reduced,
  fe_beam_joint_solids,
  fe_solid_reduced_joint_solids,
  fe_solid_reduced_extrapolated
};
[[nodiscard]] const char* to_string(StudyModel m) noexcept;
[[nodiscard]] bool is_fe(StudyModel m) noexcept;
/// Whether a model records its sensitivity when the study asks for it ([study] sensitivity):
/// the analytic models, the FE beam leg and the reduced solid leg, each also with its joints as
/// the joint solids (the models with exact derivatives; the reduced solid leg's for every input
/// but, with distributing faces, D and d; with joint solids condensed from [joints], not read
/// from the joint stiffness file, also the joint solids' own inputs).
[[nodiscard]] bool records_sensitivity(StudyModel m) noexcept;
[[nodiscard]] std::vector<std::string> study_model_names();

/// How one pose set of a study is generated.
///  subworkspace: the grid of Eq. 44 (configuration I) or Eq. 45 (III), n1 x n2 points
///                including the interval ends (analytic::subworkspace_pose);
///  list:         explicit coordinates (q3 "home" when not given);
///  random:       the first `count` feasible poses (IK + every limit) of the seeded uniform
///                sampling of geometry::sample_workspace in `box`;
///  boundary:     `count` directions in the (q1, q2) plane at q3 = centre_q3 (default: the
///                middle of the longest feasible run of q3 at the home (q1, q2), since the
///                home pose itself sits on a stroke bound; with `slices` = N > 1, N slices at
///                the middles of N equal parts of that run, pose index = slice * count + k,
///                which samples the 3-D boundary's side); along each, from the home (q1, q2)
///                out to the edge of `box`, the last feasible pose before the first infeasible
///                one, scanned in 256 steps and bisected to 1e-9 rad.
struct PoseSet {
  enum class Kind { subworkspace, list, random, boundary } kind = Kind::subworkspace;
  std::string name;  ///< unique within the study; names its .pvd and report section
  geometry::Configuration configuration = geometry::Configuration::I;
  std::array<int, 2> grid{37, 73};                                ///< subworkspace
  std::vector<std::array<std::optional<double>, 3>> coordinates;  ///< list: q (rad, rad, m); nullopt = home
  std::size_t count = 0;                                          ///< random, boundary
  std::size_t slices = 1;                                         ///< boundary: q3 slices
  std::uint64_t seed = 1;                                         ///< random
  std::optional<geometry::CoordinateBox> box;  ///< random, boundary; nullopt: default_workspace_box()
  std::optional<double> centre_q3;             ///< boundary: the slice's q3 (m); nullopt: see above
};
[[nodiscard]] const char* to_string(PoseSet::Kind k) noexcept;

/// What a batch writes besides the store.
///  vtk: one leg .vtu per pose with an FE beam result (the six unit load cases' displacement
///       and section forces) and one .pvd per pose set over its poses (false).
///  solid_reduced_vtk_stride: with vtk, the reduced solid leg (fe_solid_reduced) is drawn as the
///       full solid (~30 MB per pose at tet10 1.5 mm) only at the poses whose index in their set
///       is a multiple of this (0: at none; 1: at every pose; default 0).
struct StudyOutputs {
  bool vtk = false;
  std::int64_t solid_reduced_vtk_stride = 0;
};

/// The largest [study] monte_carlo_samples: a million samples per pose and model.
inline constexpr std::int64_t kMaxStudyMonteCarloSamples = 1'000'000;

/// The study. `content_hash` is FNV-1a-64 of the case's canonical TOML without [case],
/// [pose], [workspace], [study.poses] and [study.outputs]: everything that decides a pose's
/// result, so that it keys the results store (batch/result_store.hpp).
struct StudySpec {
  std::vector<StudyModel> models;   ///< in the order given, no duplicates
  std::vector<PoseSet> pose_sets;   ///< at least one
  double compare_tolerance = 1e-6;  ///< relative tolerance of the per-entry verdict
  /// Impose the joint-angle, stroke and interference limits of Section 2.2 (a violating pose
  /// fails with the violation). false evaluates every pose inverse kinematics solves, as the
  /// paper's Figs. 8/9 do over the whole rectangle of Eqs. 44/45.
  bool check_limits = true;
  /// Record at every pose, for the models that can (records_sensitivity), the derivatives of
  /// the diagonal entries, eigenvalues, trace(K^-1) and KSI with respect to every input, and
  /// with the case's [sensitivity] uncertain inputs their first-order bands (docs/sensitivity.md).
  bool sensitivity = false;
  /// With sensitivity and the case's [sensitivity] uncertain inputs: the Monte Carlo samples
  /// of each analytic model and beam leg at every pose, and of the reduced solid legs; a leg with
  /// joint solids draws none when only Ksp and Krp are uncertain; a leg whose solids the spread
  /// changes (its joint solids, the reduced leg's link bodies) draws the first [sensitivity]
  /// solid_monte_carlo_samples of them (batch::why_no_monte_carlo; 0: first order only). Every pose draws the same
  /// samples, from [sensitivity] seed (common random numbers: each sample is one leg of the
  /// population, and the maps differ from pose to pose by the response, not by the draws).
  std::int64_t monte_carlo_samples = 0;
  /// fe_solid_reduced_extrapolated: the ratio r between its three element sizes, in [1.1, 3].
  double extrapolation_ratio = 1.5;
  /// fe_solid_reduced_extrapolated: the observed orders accepted as asymptotic. The default is
  /// tet10's formal order for K give or take half: K is an energy quantity, and order-k
  /// elements converge in energy as h^(2k), 4 for tet10 (k = 2) where the field is smooth.
  std::array<double, 2> extrapolation_orders{2.0, 6.0};
  StudyOutputs outputs;
  std::uint64_t content_hash = 0;
};

}  // namespace pkm::casefile
