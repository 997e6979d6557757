subgrade_test(scenarios_test
  SOURCES packing_test.cpp soft_contact_test.cpp plate_load/config_test.cpp plate_load/config_choices_test.cpp plate_load/config_traps_test.cpp
          plate_load/plate_load_test.cpp
          plate_load/outputs_test.cpp plate_load/specimen_test.cpp plate_load/metrics_test.cpp
  LIBS subgrade_scenarios)
subgrade_test(din18134_test
  SOURCES din18134_test.cpp
  LIBS subgrade_din18134)
# The cyclic protocol: its schedule, bad schedules, cycle detection on a synthetic series.
subgrade_test(cyclic_test
  SOURCES plate_load/cyclic_schedule_test.cpp plate_load/cyclic_cycles_test.cpp
  LIBS subgrade_scenarios nlohmann_json::nlohmann_json)
# The deposition's rest criterion (particles.settle_until = "rest") on the tiny preset.
subgrade_test(deposition_rest_test
  SOURCES plate_load/deposition_rest_test.cpp
  LIBS subgrade_scenarios)
# The rotational soft contact: DEM against its independent reference.
subgrade_test(rotational_soft_contact_test
  SOURCES rotational_soft_contact_test.cpp
  LIBS subgrade_scenarios)
# Array configuration keys and the Kelvin-chain foundation's keys.
subgrade_test(config_array_test
  SOURCES plate_load/config_array_test.cpp
  LIBS subgrade_scenarios)
# The strike-off of an imported specimen (particles.strike_off) on a hand-made packing and tiny.
subgrade_test(strike_off_test
  SOURCES plate_load/strike_off_test.cpp
  LIBS subgrade_scenarios)
