# pkm::joints: stiffness extraction from the S and R joint solids (bonded and in contact),
# load-deflection curves, mesh levels and Richardson, the joint stiffness data, the K10 change.
pkm_add_library(joints SOURCES bonded_extraction.cpp joint_contact.cpp contact_tangent.cpp contact_tangent_derivatives.cpp joint_extraction.cpp joint_k10_change.cpp)
target_link_libraries(pkm_joints PUBLIC pkm::casefile pkm::sensitivity pkm::mesh pkm::fem pkm::analytic PRIVATE fmt::fmt)
