#include "mesh/leg_reduced_model.hpp"

namespace pkm::mesh {

LegFeModel build_leg_reduced_model(const geometry::LegState& st, const LegFeProperties& props,
                                   const LegSolidOptions& options, SuperelementCache& cache) {
  return build_leg_reduced_model(st, props, options,
                                 [&cache](std::size_t, const LinkBody& body) { return cache.link(body); });
}

LegFeModel build_leg_reduced_model(const geometry::LegState& st, const LegFeProperties& props,
                                   const LegSolidOptions& options, const LinkBodySource& body_of) {
  validate(props);
  validate(options);
  LegFeModel leg;
  fem::Model& m = leg.model;
  leg.reference_node = m.add_node(options.reference_point_m);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& f = st.limbs[i];
    const auto body = body_of(i, link_body(f.link_length_m, props, options));
    fem::Mat3 r;
    r.col(0) = f.link_axis;
    r.col(1) = f.r_joint_axis;
    r.col(2) = f.link_axis.cross(f.r_joint_axis);
    const fem::NodeId link_first = m.add_node(f.r_joint_centre);
    const fem::NodeId link_last = m.add_node(f.s_joint_centre);
    const std::array<fem::NodeId, 2> ends{link_first, link_last};
    m.add_superelement(body, ends, r);
    const int link_part =
        add_limb_around_link(leg, f, static_cast<int>(i), props, options.joint_springs, link_first, link_last);
    leg.limbs[i].link_nodes = {link_first, link_last};
    leg.superelement_part.push_back(link_part);
  }
  leg.part_names.emplace_back("platform");
  leg.rigid_part = static_cast<int>(leg.part_names.size()) - 1;
  return leg;
}

}  // namespace pkm::mesh
