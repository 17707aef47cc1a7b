# pkm::mesh: Gmsh SDK adapters and model builders (Gmsh lives only here, linked PRIVATE).
pkm_add_library(mesh SOURCES
  gmsh_session.cpp
  tube_mesher.cpp)
target_link_libraries(pkm_mesh PUBLIC pkm::fem PRIVATE Gmsh::Gmsh)

# The leg at a pose (lead): beam model from the geometry's joint frames.
target_sources(pkm_mesh PRIVATE leg_beam_model.cpp leg_solid_model.cpp)
target_link_libraries(pkm_mesh PUBLIC pkm::geometry PRIVATE fmt::fmt)

# Solid models of the S and R joints for stiffness extraction (issue 6).
target_sources(pkm_mesh PRIVATE joint_models.cpp hertz_models.cpp joint_contact.cpp)
