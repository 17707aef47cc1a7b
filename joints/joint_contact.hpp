#pragma once
// The S and R joints with a frictionless unilateral contact interface instead of the bonded
// one (fem/contact/contact.hpp). The parts are meshed conformingly as for the bonded model
// (mesh/joint_models.hpp); then the elements of the master part get their own copies of the
// interface nodes they share with the slave part, so that the two touch without sharing nodes.
//
//   S joint: slave = the ball's cap (part 0, "stud"), master = the socket (part 1,
//            "housing"). The only interface.
//   R joint, radial loads: a clevis pin is press-fitted in the clevis lugs and the link eye
//            turns on it: the pin stays bonded to both lugs (shared nodes), and only the pin /
//            eye-bore interface is frictionless contact: slave = the pin's surface inside the
//            eye bore (part 0, "pin"), master = the eye's bore (part 1, "eye").
//   R joint, axial loads (along the pin, y): the frictionless eye slides along the pin across
//            the axial gap g until its side face bears on the facing lug's inner face (the
//            thrust face): slave = the eye's two side faces, master = the lugs' inner faces,
//            initial gap g (the axial play, geometric; the radial clearance does not apply).
//            Only nodes whose normal projection lands on the lug face are paired (the eye's
//            arm overhangs the lug's edge). The pin / eye-bore interface carries no load under
//            a pure axial force on a frictionless pin and is left out: the eye is separated
//            from the pin (its own bore nodes) and guided radially by the held reference
//            translations ux, uz instead. The secant stiffness (from the unloaded state)
//            includes the play g; the tangent between load steps on the closed face does not.
//   R joint, both (the contact tangent's model, contact_tangent.hpp): the pin / eye-bore and
//            the thrust-face interfaces in one problem, the eye bearing on the +y lug face with
//            the play taken up (small sliding cannot carry it across while the bore holds it)
//            and the bore's normals normal to the pin axis; only the spin ry held.
//   A clearance opens every initial gap of the S ball/socket and R pin/bore interfaces by the
//   same amount c (a ball, a pin, 2 c smaller in diameter than its bore).
//
// Loading: a force F d at the joint centre's reference node (RBE2 to the loaded face),
// mounting faces held, and the rigid-body modes that the frictionless interface frees held
// at the reference node:
//   S joint: the ball spins freely about its centre: the reference rotations are held.
//   R joint, radial: the eye spins about the pin axis (y) and slides along it: the reference
//            rotations are held (the spin; the tilts are carried by the contact anyway) and
//            the reference translation uy is held.
//   R joint, axial: the reference rotations and ux, uz are held (the guidance of the pin).
//   A direction that is neither radial (d . y = 0) nor axial (d = +-y) is refused for the R
//   joint (std::invalid_argument).
// The normal contact forces of S pass through the centre and those of R are normal to the
// pin axis, so the held DOFs carry (almost) no reaction under the S axial and the R radial
// loads (under the R axial load the lug face tilts as the lug bends, and the held ux, uz,
// rotations carry what the tilted face pushes sideways). Under the S radial load they do: the force at the centre bends
// the neck, and the held rotations of the loaded face carry that moment (the face is guided, where the moment-free
// bonded extraction of joint_models.hpp leaves it free to turn), so the S radial contact value is not comparable with
// the bonded Ksp radial value, only with the bonded value with the same boundary conditions. The bonded comparison uses
// the same boundary conditions: k_bonded = 1 / (d_F^T K_FF^-1 d_F), K_FF the block of the bonded model's condensed 6x6
// stiffness at the reference node over its free translations F (the held DOFs at zero displacement). It is >= the
// contact stiffness (contact only relaxes the bonded interface: unilateral, no tangential tie, penalty compliance,
// clearance) for every interface but the R thrust face: that load path (eye side face on one lug face) is not in the
// bonded model (eye tied to the pin, open axial gaps), so the bonded R axial value is a comparison there, not a bound
// (JointContactCurve::bonded_is_bound).
//
// Limits: those of fem/contact/contact.hpp (small sliding, fixed pairing and normals, no friction,
// penalty).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fem/contact/contact.hpp"
#include "fem/contact/load_step.hpp"
#include "mesh/joint_models.hpp"

namespace pkm::joints {

/// Which surfaces touch.
enum class JointContactInterface {
  ball_in_socket,   ///< S: the ball's cap on the socket
  pin_in_eye_bore,  ///< R radial: the pin in the eye's bore
  eye_on_lug_face,  ///< R axial: the eye's side faces on the lugs' inner faces, across the axial play
  /// R, both at once (the contact tangent's model): the pin in the eye bore, and the eye's side
  /// faces on the lugs' inner faces across the axial play, two interfaces of one problem
  pin_in_bore_and_eye_on_lug_face,
};
/// Which parts touch and which reference DOFs the frictionless interface needs held.
struct JointContactLayout {
  JointContactInterface interface = JointContactInterface::ball_in_socket;
  int separated_part = 1;  ///< its interface nodes shared with part 0 get their own copies (S housing, R eye)
  /// The loaded part (coupled to the reference node) carries the slave surface (S: the ball;
  /// R thrust face: the eye's side faces), or the master (R radial: the eye bore; the pin is
  /// the slave). A rigid motion of the loaded part along d changes a paired node's gap by
  /// +n.d per unit (slave loaded) or -n.d (master loaded), n the master's outward normal.
  bool loaded_part_is_slave = true;
  fem::DofMask held_reference = fem::kRotations;
  std::string free_modes;  ///< what the frictionless interface frees and how it is held (for reports)
};
/// S joint (parts stud, housing) or R joint (parts pin, eye, lug_neg_y, lug_pos_y); throws
/// std::invalid_argument for other parts or an R direction neither radial nor axial.
JointContactLayout joint_contact_layout(const mesh::JointMesh& joint, const fem::Vec3& direction);

struct JointContactModel {
  mesh::JointModel joint;  ///< mesh_nodes: the model node of each mesh node (the slave-side original)
  JointContactLayout layout;
  std::vector<std::int32_t> duplicated_mesh_nodes;  ///< the interface nodes given a master-side copy
  std::vector<fem::NodeId> duplicate_of_interface;  ///< the copy of each duplicated_mesh_nodes[i]
  std::vector<fem::SurfaceFace> slave_faces;
  std::vector<fem::SurfaceFace> master_faces;
  double initial_separation_m = 0.0;  ///< the geometric gap the pairing bridges (R thrust: the axial play g; else 0)
  /// pin_in_bore_and_eye_on_lug_face only: the thrust face's interface (slave_faces and
  /// master_faces are the bore's; initial_separation_m is the play).
  std::vector<fem::SurfaceFace> thrust_slave_faces, thrust_master_faces;
};
/// fem::Model node ids: the mesh nodes 0..n-1 (in mesh order), then the copies, then the
/// reference node. `held_reference`, when given, replaces the layout's held reference DOFs
/// (the contact tangent frees the R joint's tilts, which the radial contact carries). Throws
/// std::invalid_argument (joint_contact_layout).
JointContactModel make_joint_contact_model(const mesh::JointMesh& joint, const fem::Vec3& direction,
                                           const fem::DofMask* held_reference = nullptr);

/// The R joint's bore and thrust face in one model (pin_in_bore_and_eye_on_lug_face): the
/// radial model's parts and copies (the eye separated from the pin), the bore's interface and
/// the eye's side faces on the lugs' inner faces as a second one; the reference node's ry (the
/// spin) held, its other DOFs free: the bore carries ux, uz and, with the thrust face, the
/// tilts; the thrust face carries uy, so the slide along the pin couples with the tilts as in
/// the joint. Throws std::invalid_argument for a mesh that is not an R joint's.
[[nodiscard]] JointContactLayout revolute_bore_and_thrust_layout();
[[nodiscard]] JointContactModel make_revolute_bore_and_thrust_model(const mesh::JointMesh& joint);

/// The contact models' weak spring to ground on the reference node's translations:
/// kStabilisingSpringFactor x E_min x 1 mm (see make_joint_contact_model). It is in parallel
/// with the joint along the load; joint_contact_curves subtracts its share k delta from the
/// load, so the reported curve is the joint's own, and refuses a step where it carries half
/// the load or more (the contact does not carry it).
inline constexpr double kStabilisingSpringFactor = 1e-6;
[[nodiscard]] core::Matrix6 stabilising_spring(const mesh::JointMesh& joint);

/// One load step: its point of the curve and the contact solver's figures.
struct ContactLoadStep : fem::LoadDeflectionPoint {
  double spring_force_n = 0.0;  ///< the stabilising spring's share k delta of the load (subtracted in the secant)
  int factorizations = 0;  ///< numeric factorizations among the iterations (0: every set reached by low-rank updates)
  std::int64_t update_rows = 0;  ///< contact rows solved for the low-rank updates (fem::ActiveSetMatrix)
  double factor_seconds = 0.0, update_seconds = 0.0, solve_seconds = 0.0;  ///< fem::ContactSolution's
  std::size_t paired_nodes = 0;
  double normal_force_n = 0.0;  ///< sum of p A over the active nodes
};

struct JointContactOptions {
  double clearance_m = 0.0;
  double penalty_factor = 100.0;  ///< eps = factor * E_min / h, h the shortest edge of the slave faces
  /// > 0: this eps (N/m^3) instead, e.g. a tangent's own on a moved mesh (a shape derivative's
  /// difference holds it); negative or not finite: std::invalid_argument
  double penalty_n_per_m3 = 0.0;
  double penetration_tolerance_m = 1e-7;
  int max_iterations = 40;
};

/// The fem::ContactOptions of a joint contact model: penalty factor x E_min / h (h the
/// shortest edge of the slave faces), the clearance (not on the R thrust face, whose gap is
/// the geometric play), a pairing radius max(2 h, 10 c) plus the model's initial separation,
/// and on the thrust face the edge filter max_tangential_offset = 0.05 h.
[[nodiscard]] fem::ContactOptions joint_contact_options(const mesh::JointMesh& joint, const JointContactModel& model,
                                                        const JointContactOptions& options);
/// The contact problem of a joint contact model (which must outlive it): one interface with
/// joint_contact_options; the bore-and-thrust model's two interfaces each with its own model's
/// pairing options (the bore: the clearance, radius max(2 h, 10 c), normals normal to the pin
/// axis; the +y thrust face: the play taken up, i.e. a clearance of minus the play, radius 2 h
/// plus the play, the edge filter 0.05 h), and one penalty from the shorter of their slave
/// edges.
[[nodiscard]] std::unique_ptr<fem::ContactProblem> make_joint_contact_problem(const mesh::JointMesh& joint,
                                                                              const JointContactModel& model,
                                                                              const JointContactOptions& options);

/// The contact solution's fields on the contact model's mesh (points: the mesh nodes, then
/// the master-side copies; cells: tet10 in pkm::fem's = VTK's node order).
struct JointContactFields {
  double load_n = 0.0;
  fem::Vec3 direction = fem::Vec3::Zero();
  std::vector<fem::Vec3> points;
  std::vector<std::array<std::int32_t, 10>> cells;
  std::vector<std::int32_t> cell_part;
  Eigen::MatrixXd displacement_m;  ///< 3 x points
  Eigen::VectorXd von_mises_pa;    ///< per point, the element-node stresses averaged over the elements sharing it
  /// Per point: paired slave nodes carry their values; every other point NaN (pressure, gap)
  /// and 0 (active, paired).
  Eigen::VectorXd contact_pressure_pa, gap_m;
  std::vector<std::int32_t> active, paired;
};

/// The fields of a solution `s` of the contact model `c` (of `joint`, DOFs `dofs`) at the load
/// `load_n` along `direction`; the pressure, gap and status of its paired nodes as `s` gives
/// them (a difference of two solutions gives the increments).
[[nodiscard]] JointContactFields contact_solution_fields(const JointContactModel& c, const fem::DofMap& dofs,
                                                         const fem::ContactSolution& s, double load_n,
                                                         const fem::Vec3& direction, const mesh::JointMesh& joint);

/// The contact status of the paired slave nodes after one load step, as points (reference
/// positions): a solve of the same joint on another mesh can start its active set from it
/// (each paired node takes the status of the nearest point): a warm start across meshes.
struct ContactStatusPoints {
  std::vector<fem::Vec3> points;
  std::vector<char> active;
};

/// One direction's load-deflection curve.
struct JointContactCurve {
  std::string direction_name;               ///< a label for messages and tables (the extraction's: mesh::name)
  fem::Vec3 direction = fem::Vec3::Zero();  ///< the unit load direction (signed)
  std::vector<ContactLoadStep> steps;
  double bonded_n_per_m = 0.0;            ///< the bonded stiffness with the same boundary conditions
  bool bonded_is_bound = true;            ///< false for the R thrust face (a different load path; see above)
  std::string free_modes;                 ///< the layout's free_modes
  double seconds = 0.0;                   ///< the contact solves of this curve (model and pairing included)
  std::int64_t dofs = 0;                  ///< full DOFs of the contact model (interface copies included)
  ContactStatusPoints first_step_status;  ///< after the first load (for a finer mesh's start)
};

/// The load-deflection curves along the unit directions d at the loads (N, increasing; the
/// first is the preload), one contact solve per load, the active set warm-started from the
/// previous load step; one contact model, pairing and symbolic factorization per interface
/// (JointContactInterface) in turn. With `fields_step` >= 0 the fields of that load step of every direction
/// are returned in `fields` (one per direction). With `start` (one entry per direction, e.g.
/// the curves of a coarser mesh of the same joint and loads: their first_step_status) the
/// first load's active set starts from it instead of the touching nodes; the solution does
/// not depend on the start (the same minimiser), only the number of iterations does. Throws
/// fem::ContactError when a load cannot be carried (pulled out of an open socket, a missing
/// support), std::invalid_argument for bad loads, a `start` of the wrong size or an R
/// direction neither radial nor axial.
std::vector<JointContactCurve> joint_contact_curves(const mesh::JointMesh& joint,
                                                    const std::vector<fem::Vec3>& directions,
                                                    const std::vector<std::string>& direction_names,
                                                    const std::vector<double>& loads_n,
                                                    const JointContactOptions& options, int fields_step = -1,
                                                    std::vector<JointContactFields>* fields = nullptr,
                                                    const std::vector<ContactStatusPoints>* start = nullptr,
                                                    const std::function<void(const JointContactCurve&)>& on_curve = {});

/// One direction's curve (joint_contact_curves with one direction, no bonded value).
std::vector<ContactLoadStep> joint_contact_load_deflection(const mesh::JointMesh& joint, const fem::Vec3& direction,
                                                           const std::vector<double>& loads_n,
                                                           const JointContactOptions& options);

/// The bonded stiffness along d with the contact model's boundary conditions
/// (joint_contact_layout: the held reference DOFs), from the bonded condensed 6x6 stiffness.
double bonded_stiffness_same_bcs(const core::Matrix6& condensed_stiffness, const fem::Vec3& direction,
                                 fem::DofMask held_reference);
/// The same, condensing the bonded model of `joint`.
double bonded_stiffness_same_bcs(const mesh::JointMesh& joint, const fem::Vec3& direction);

}  // namespace pkm::joints
