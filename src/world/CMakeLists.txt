# The DEM world. Bullet is linked PRIVATE and only src/world/bullet/ includes its headers.
add_library(subgrade_world STATIC
  dem_world.cpp
  body_store.cpp
  contact_model.cpp
  candidate_list.cpp
  pair_partition.cpp
  pair_loop.cpp
  integrator.cpp
  health.cpp
  world_state.cpp
  contact_geometry.cpp
  burgers_support.cpp
  rotational_support.cpp
  bullet/collision_adapter.cpp
)
target_link_libraries(subgrade_world
  PUBLIC subgrade_core subgrade_rheology
  PRIVATE PkgConfig::BULLET subgrade_parallel)
subgrade_warnings(subgrade_world)
