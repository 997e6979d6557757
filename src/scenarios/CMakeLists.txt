# DIN 18134 load schedule and Ev evaluation: pure (core and Eigen only).
add_library(subgrade_din18134 STATIC din18134.cpp)
target_link_libraries(subgrade_din18134 PUBLIC subgrade_core)
subgrade_warnings(subgrade_din18134)

# Scenario builders shared by the apps and the tests.
add_library(subgrade_scenarios STATIC
  packing.cpp
  soft_contact.cpp
  rotational_soft_contact.cpp
  materials.cpp
  plate_load/config.cpp
  plate_load/config_keys.cpp
  plate_load/config_choices.cpp
  plate_load/config_validate.cpp
  plate_load/plate_load.cpp
  plate_load/run.cpp
  plate_load/preflight.cpp
  plate_load/output_folder.cpp
  plate_load/checkpoint_files.cpp
  plate_load/time_series_csv.cpp
  plate_load/frame_series.cpp
  plate_load/stepper.cpp
  plate_load/scenario_run.cpp
  plate_load/metrics.cpp
  plate_load/din.cpp
  plate_load/cyclic.cpp
  plate_load/cyclic_cycles.cpp
  plate_load/deposition_rest.cpp
  plate_load/foundation_chain.cpp
  plate_load/strike_off.cpp
)
target_link_libraries(subgrade_scenarios
  PUBLIC subgrade_core subgrade_world subgrade_reference subgrade_io subgrade_din18134
  PRIVATE PkgConfig::TOMLPP nlohmann_json::nlohmann_json Threads::Threads)
subgrade_warnings(subgrade_scenarios)

# Parameter studies (plate-load sweep / collect): tables, job lists, results and ensembles.
add_library(subgrade_sweep STATIC
  sweep/sweep_table.cpp
  sweep/sweep_jobs.cpp
  sweep/sweep_results.cpp
  sweep/ensemble.cpp
)
target_link_libraries(subgrade_sweep
  PUBLIC subgrade_scenarios
  PRIVATE nlohmann_json::nlohmann_json)
subgrade_warnings(subgrade_sweep)
