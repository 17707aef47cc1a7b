# pkm::mesh: Gmsh SDK adapters and model builders: the leg at a pose (beam, solid, solid with
# its links as superelements, their on-disk cache) and the S and R joint solids, condensed into
# joint superelements for the assembled leg. Gmsh lives only here, linked PRIVATE.
pkm_add_library(mesh SOURCES
  gmsh_session.cpp
  tube_mesher.cpp
  leg_beam_model.cpp
  leg_solid_model.cpp
  link_body.cpp
  superelement_cache.cpp
  leg_reduced_model.cpp
  reduced_leg_expansion.cpp
  joint_models.cpp
  joint_names.cpp
  joint_superelement.cpp
  joint_drawing.cpp
  mesh_options.cpp)
target_link_libraries(pkm_mesh PUBLIC pkm::fem pkm::geometry PRIVATE Gmsh::Gmsh fmt::fmt)
# What `pkmfem` (the analytic commands) links of this room.
pkm_light_sources(joint_names.cpp mesh_options.cpp)
