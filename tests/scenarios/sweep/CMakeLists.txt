subgrade_test(sweep_test
  SOURCES sweep_table_test.cpp sweep_jobs_test.cpp ensemble_test.cpp sweep_results_test.cpp
  LIBS subgrade_sweep)
