#pragma once
// One pose of a case through the FE pipeline: the leg model built by mesh/, solved for the
// six unit load cases at the reference node, condensed to the 6x6 stiffness there.
#include <Eigen/Core>
#include <memory>
#include <ostream>

#include "analytic/stiffness_matrix.hpp"
#include "casefile/case_file.hpp"
#include "fem/static_analysis.hpp"
#include "mesh/leg_beam_model.hpp"

namespace pkm::pipeline {

/// The FE properties of a case: [physical] E and tube, Ksp, Krp, the drive stiffness
/// 1/C with C = mu_c ds p / (2 Ksm) (Eqs. 38-40), and [fe] poisson_ratio.
[[nodiscard]] mesh::LegFeProperties fe_properties(const casefile::CaseFile& c);

/// What the leg of `fe` is built from: fe_properties with fe's Poisson ratio and, for
/// joints given as matrices (bonded_solids, contact_tangent_solids), the case's joint matrices
/// (pipeline/joint_solids.hpp: built once per process, then cached).
[[nodiscard]] mesh::LegFeProperties leg_properties(const casefile::CaseFile& c, const casefile::FeSpec& fe);

/// The beam leg's options of a case's [fe] (theory, elements, joint springs), the wrench at
/// `reference_point_m`.
[[nodiscard]] mesh::LegBeamOptions beam_options(const casefile::FeSpec& fe, const Eigen::Vector3d& reference_point_m);

/// The solid legs' options of a case's [fe] (elements, mesh, face coupling, joint springs), the
/// wrench at `reference_point_m`.
[[nodiscard]] mesh::LegSolidOptions solid_options(const casefile::FeSpec& fe, const Eigen::Vector3d& reference_point_m);

/// The FE model and its solution. Heap-held as a whole: `analysis` refers to `leg.model`.
struct FeEvaluation {
  mesh::LegFeModel leg;
  std::unique_ptr<fem::StaticAnalysis> analysis;
  fem::StaticSolution unit_loads;       ///< the six unit wrenches at the reference node (Fx..Mz)
  fem::Condensation condensation;       ///< K about the reference point, physical units, frame O
  analytic::StiffnessMatrix stiffness;  ///< the same K in the convention asked for (comparable with the analytic K)
  double seconds = 0.0;                 ///< build + solve + condense
};

/// Where the reduced solid leg's link superelements come from.
enum class LinkBodies {
  store,           ///< the process's superelement store, with their interior recovery (superelement_store.hpp)
  stiffness_only,  ///< condensed for a Monte Carlo sample, their stiffness only (sampled_link_bodies.hpp)
};

/// Builds and solves the FE model of `state` as the case's [fe] says, with the wrench
/// applied at convention.reference_point_m; `stiffness` is K in `convention` (in_convention_of:
/// an analytic K passed as `convention` gives an FE K to compare it with entry by entry; a
/// default StiffnessMatrix, the physical K about the origin). `fe` overrides the case's [fe] (the CLI's --fe,
/// --theory). Throws casefile::CaseError for an FE variant that does not exist yet, fem/mesh errors otherwise. With
/// `log`, each stage (meshing, assembly and factorization, solves) is announced and timed there as a plain line: the
/// solid leg takes seconds to minutes. `links` says where a reduced solid leg's link bodies
/// come from (a leg of stiffness-only bodies recovers no interior field).
[[nodiscard]] std::unique_ptr<FeEvaluation> evaluate_fe(const casefile::CaseFile& c, const casefile::FeSpec& fe,
                                                        const geometry::LegState& state,
                                                        const analytic::StiffnessMatrix& convention,
                                                        std::ostream* log = nullptr,
                                                        LinkBodies links = LinkBodies::store);

/// evaluate_fe for a command about one case: a numerical failure of the FE model (a singular
/// or indefinite stiffness) is rethrown as a numerical error that starts with the case file
/// and names the [physical] stiffnesses the model was built from.
[[nodiscard]] std::unique_ptr<FeEvaluation> evaluate_case_fe(const casefile::CaseFile& c, const casefile::FeSpec& fe,
                                                             const geometry::LegState& state,
                                                             const analytic::StiffnessMatrix& convention,
                                                             std::ostream* log = nullptr);

}  // namespace pkm::pipeline
